// Parameter YAML layered over the bundled defaults and compiled into the inverse model with the
// bundled subject (lowerlimb/inverse_model.hpp, model/compile.hpp): the parameters are read where
// the model description refers to them, so the harness builds the model.
#include "fuzz/fuzz_input.hpp"
#include "lowerlimb/inverse_model.hpp"
#include "lowerlimb/inverse_run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const jointload::lowerlimb::LoadedSubject base =
      jointload::lowerlimb::load_subject(jointload::lowerlimb::default_subject_path());
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::kin::Subject subject = base.subject;
    subject.parameters_path = jointload::fuzz::scratch_file(text, "parameters.yaml");
    jointload::lowerlimb::build_inverse_model(subject, base.kinematics);
  });
}
