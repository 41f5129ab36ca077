// Forward-model case YAML (lowerlimb/forward_case.hpp), read and validated.
#include "lowerlimb/forward_case.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    const auto c =
        jointload::lowerlimb::read_forward_case(jointload::fuzz::scratch_file(text, "case.yaml"));
    jointload::lowerlimb::validate(c);
  });
}
