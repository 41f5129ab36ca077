// CSV tables (common/table.hpp): parse, then read every cell as a number.
#include "common/table.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    const jointload::Table table = jointload::parse_csv(text, "fuzz.csv");
    for (std::size_t r = 0; r < table.rows(); ++r)
      for (std::size_t c = 0; c < table.columns.size(); ++c) {
        double value = 0.0;
        jointload::parse_double(table.text(r, static_cast<int>(c)), value);
      }
    if (!table.columns.empty()) table.numbers(table.columns.front());
  });
}
