#include "lowerlimb/inverse_model.hpp"

#include "common/output.hpp"
#include "lowerlimb/knee_elements.hpp"
#include "model/compile.hpp"

namespace jointload::lowerlimb {

std::string default_model_path() {
  return (data_dir() / "models" / "outten2005_knee.yaml").string();
}

std::string default_parameters_path() {
  return (data_dir() / "parameters" / "outten2005.yaml").string();
}

InverseModel build_inverse_model(const kin::Subject& subject,
                                 const kin::FittedKinematics& kinematics,
                                 const std::string& description) {
  return build_inverse_model(subject, kinematics, description, "");
}

InverseModel build_inverse_model(const kin::Subject& subject,
                                 const kin::FittedKinematics& kinematics,
                                 const std::string& description,
                                 const std::string& generated_parameters) {
  model::ElementRegistry registry;
  register_knee_elements(registry, RegistrationContext{subject, kinematics});
  model::CompileOptions options;
  options.parameters_override = subject.parameters_path;
  options.generated_parameters = generated_parameters;
  options.generated_parameters_source = "sampled parameters";
  if (!subject.acl_present) options.excluded_ligament_groups.push_back("acl");
  if (!subject.pcl_present) options.excluded_ligament_groups.push_back("pcl");
  InverseModel m;
  m.subject = subject;
  m.model = model::compile_model(description.empty() ? default_model_path() : description, registry,
                                 options);
  return m;
}

}  // namespace jointload::lowerlimb
