// Registration tables (kinematics_input/registration_table.hpp) from CSV text.
#include "common/table.hpp"
#include "fuzz/fuzz_input.hpp"
#include "kinematics_input/registration_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::kin::registration_from_table(jointload::parse_csv(text, "fuzz.csv"));
  });
}
