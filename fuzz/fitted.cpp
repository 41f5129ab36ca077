// Fitted-kinematics YAML, the output of `jointload fit` read back (kinematics_input/
// fitted_kinematics.hpp).
#include "fuzz/fuzz_input.hpp"
#include "kinematics_input/fitted_kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::kin::FittedKinematics::from_fitted_yaml(
        jointload::fuzz::scratch_file(text, "fitted.yaml"));
  });
}
