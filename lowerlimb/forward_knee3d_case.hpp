#pragma once
// A run of Engin's 3-D knee as data (conventions: lowerlimb/forward_knee3d_model.hpp): the model,
// the start pose's pins, the pulse, the contact mode, the integrator and the stop rule, read from
// a case YAML (bundled default: data/forward3d/default_case.yaml).
#include <limits>
#include <string>

#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/forward_knee3d_engin.hpp"
#include "lowerlimb/forward_knee3d_model.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {

struct Knee3dCase {
  std::string source;  // file the case came from (messages)
  Knee3dModel model;   // ligament reference lengths set by run_forward3d
  LigamentReference ligament_reference = LigamentReference::StartPose;
  Knee3dPose reference_pose;  // full extension (registration; ExtensionRatio lengths)
  Knee3dStartSpec start;
  Knee3dPose start_guess;  // Newton's first guess for the start pose (e.g. the reference pose)
  Knee3dPulse pulse;
  // Unilateral: a condyle whose contact force would pull is released (it flies free of the
  // femur, the other contact stays) and re-contacts when its gap closes (forward_knee3d_run.hpp).
  bool unilateral_contact = false;
  double dt_s = 1e-4;
  numerics::NewmarkOptions newton;
  Integrator integrator = Integrator::Newmark;
  double rho_infinity = 1.0;
  StopRule stop_rule = StopRule::TurningPoint;
  double turning_point_after_s = 0.05;
  double end_time_s = 1.0;
};

// Reads a case YAML; a missing, malformed or unknown field is an InputError naming the file, the
// line and the field.
Knee3dCase read_forward3d_case(const std::string& path);
std::string default_forward3d_case_path();  // data_dir()/forward3d/default_case.yaml
// Throws InputError (naming `source`) for out-of-range values.
void validate(const Knee3dCase& knee_case);

}  // namespace jointload::lowerlimb
