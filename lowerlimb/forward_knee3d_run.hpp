#pragma once
// Time response of Engin's 3-D knee (conventions: lowerlimb/forward_knee3d_model.hpp). A run
// solves the start pose from the case's pins (both contacts closed, at rest), sets the ligament
// reference lengths, starts with consistent accelerations and multipliers
// (dynamics::consistent_start) and integrates with numerics::newmark_step (Newmark or
// generalized-alpha, exact Jet Jacobian, step halving) at the case's dt until the stop rule; every
// row is a converged step. The turning point is the flexion's: the run stops once t >= after_s and
// the flexion angle moves against its first direction of motion (JNTMDL's rule for its extending
// pulse, "the flexion angle grows again", made direction-free); that step is not recorded. A run
// also stops (SolverFailure, with a message) when a contact leaves its surface's patch.
//
// Energies: internal = kinetic + ligament elastic (dynamics::energy); external = work of the
// pulse, the trapezoidal sum of its generalized force over the coordinate increments,
// W += (Q_k + Q_k+1)/2 . (q_k+1 - q_k) (the 2-D model's rule; exact for the trapezoidal
// integrator on a linear system); balance = internal - internal(0) + lost - W, and
// drift_pct = 100 |balance| / W over the rows where W > 0 (lost: kinetic energy taken by
// re-contact impacts, unilateral contact only).
//
// Unilateral contact (Knee3dCase::unilateral_contact): when a condyle's force would go below 0
// inside a step, the step is cut at the instant it is 0 (Illinois on the step length; a row off
// the time grid) and that contact is released (dynamics::Constraint::released: no force, its
// multiplier unknown becomes the gap g along the femur's normal between the points with colinear
// normals). The other contact stays. When g would go below 0 the step is cut at g = 0 and a
// plastic impact closes the contact (the 2-D model's default law, lowerlimb/forward_impact.hpp
// with e = 0): an impulse along the closing contact's normal, the other contact's normal velocity
// kept zero, so that both normal velocities vanish after it; the kinetic energy lost is recorded.
#include <string>
#include <vector>

#include "common/output.hpp"
#include "lowerlimb/forward_knee3d_case.hpp"
#include "lowerlimb/forward_run.hpp"

namespace jointload::lowerlimb {

struct Knee3dEvent {
  double t_s = 0.0;
  std::string condyle;
  std::string kind;               // "lift_off" | "impact"
  double approach_m_per_s = 0.0;  // impact: normal approach speed
  double energy_lost_J = 0.0;     // impact
};

struct Knee3dSummary {
  ForwardStop stop = ForwardStop::EndTime;
  double end_time_s = 0.0;
  double turning_time_s = 0.0;  // NaN unless stop == TurningPoint
  Knee3dAngles start;
  double min_flexion_deg = 0.0;
  double max_abs_varus_deg = 0.0, max_abs_internal_rotation_deg = 0.0;
  std::array<double, kCondyleCount> peak_contact_N{}, min_contact_N{};
  std::vector<double> peak_ligament_N;
  double work_J = 0.0;
  double max_drift_pct = 0.0;
  double max_constraint_residual_m = 0.0;
  double mean_iterations = 0.0;  // Newton corrections per step (fresh or reused matrix)
  double mean_jacobians = 0.0;   // fresh Jacobians (Jet evaluations and factorisations) per step
  int steps = 0;
  int halved_steps = 0;
  int lift_offs = 0, impacts = 0;
  double energy_lost_J = 0.0;
  double max_gap_m = 0.0;
};

struct Knee3dRun {
  NumericTable table;  // forward3d_columns(model), first row = start pose at t = 0
  Knee3dSummary summary;
  Knee3dPose start_pose;
  Knee3dModel model;  // with the reference lengths used
  std::vector<Knee3dEvent> events;
  std::string message;  // why the run stopped early (SolverFailure), with time and state
  bool ok() const {
    return summary.stop == ForwardStop::TurningPoint || summary.stop == ForwardStop::EndTime;
  }
};

// t_s; tibia_x_m, tibia_y_m, tibia_z_m (centre of mass, femur frame); euler_z_deg, euler_x_deg,
// euler_y_deg (BodyZXY); flexion_deg, varus_deg, internal_rotation_deg; per condyle
// <c>_contact_N, <c>_gap_m, <c>_femur_{x,y,z}_m (femur frame), <c>_tibia_{x,y,z}_m (tibia
// frame); per bundle lig_<name>_N; kinetic_J, elastic_J, work_J, energy_lost_J,
// energy_balance_J; iterations.
std::vector<std::string> forward3d_columns(const Knee3dModel& model);

// Integrates one case; numerical trouble is reported in the result. Throws InputError for an
// invalid case or a start pose that cannot be solved.
Knee3dRun run_forward3d(const Knee3dCase& knee_case);

}  // namespace jointload::lowerlimb
