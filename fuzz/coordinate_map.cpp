// Coordinate-map YAML (kinematics_input/coordinate_map.hpp).
#include "kinematics_input/coordinate_map.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::kin::parse_coordinate_map(text, "fuzz.yaml");
  });
}
