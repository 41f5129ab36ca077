// Parameter YAML deep-merged over the bundled defaults (lowerlimb/parameters.hpp).
#include "lowerlimb/parameters.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::lowerlimb::load_parameters(jointload::fuzz::scratch_file(text, "parameters.yaml"));
  });
}
