#pragma once
// The knee inverse model for one subject: a model description (by default Outten's,
// data/models/outten2005_knee.yaml, whose comments say what each part is) compiled with the
// subject's parameter file layered over the description's, the bundles of an absent cruciate left
// out, and the registration-driven motion of the subject's fitted kinematics
// (lowerlimb/knee_elements.hpp). Frames and signs: lowerlimb/conventions.hpp.
//
// Model/Data split: an InverseModel is built once and only read afterwards; a model::Data is the
// per-thread workspace, and model::solve_frame(model.model, data, t) allocates nothing.
#include <string>

#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/subject.hpp"
#include "model/model.hpp"

namespace jointload::lowerlimb {

struct InverseModel {
  kin::Subject subject;
  model::Model model;
};

// data_dir()/models/outten2005_knee.yaml and data_dir()/parameters/outten2005.yaml
std::string default_model_path();
std::string default_parameters_path();

// Throws InputError naming the file, line and key when the description, the parameters or the
// subject cannot form a model. `description` empty: default_model_path().
InverseModel build_inverse_model(const kin::Subject& subject,
                                 const kin::FittedKinematics& kinematics,
                                 const std::string& description = "");
// The same with `generated_parameters` (YAML text, model::CompileOptions) layered over the
// subject's parameters: the sensitivity study's per-sample parameter changes.
InverseModel build_inverse_model(const kin::Subject& subject,
                                 const kin::FittedKinematics& kinematics,
                                 const std::string& description,
                                 const std::string& generated_parameters);

}  // namespace jointload::lowerlimb
