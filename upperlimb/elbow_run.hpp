#pragma once
// upperlimb::run_elbow_protocol — Rahman 2013's tester protocol on an ElbowModel
// (elbow_model.hpp): the model settles under gravity with the rams still (settle_s), then one
// period of the ram motion; Newmark's trapezoidal rule (numerics/newmark.hpp: no numerical
// damping, so the energy books close on the physical dissipation alone) with fixed steps.
//
// Outputs (per step of the protocol period, t from the start of the ram motion): ulna and radius
// relative to the humerus (their origins in humerus axes, body-fixed 1-2-3 angles of R_HU, R_HR:
// internal-external, adduction-abduction, flexion; elbow_description.hpp), ram displacement and
// rotation, the drives' force and torque, every force element's magnitude (tension or normal
// force) and the energy books from the start of the ram motion:
//     work of the rams W = delta(kinetic + gravity + stored) + dissipated
// with W = integral of lambda qdot over the drives and the dissipation the integral of the
// elements' dissipated power (trapezoidal sums over the steps).
#include <vector>

#include <Eigen/Core>

#include "upperlimb/elbow_model.hpp"

namespace jointload::upperlimb {

struct ElbowSample {
  double t = 0.0;  // s, from the start of the ram motion
  double ram_m = 0.0, rotation_rad = 0.0;
  Eigen::Vector3d ulna_translation = Eigen::Vector3d::Zero();    // m, humerus axes
  Eigen::Vector3d ulna_angles = Eigen::Vector3d::Zero();         // rad, body 1-2-3
  Eigen::Vector3d radius_translation = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d radius_angles = Eigen::Vector3d::Zero();       // rad
  double ram_force_N = 0.0, ram_torque_N_m = 0.0;
  std::vector<double> element_N;  // magnitude of each force element (model order)
  double kinetic_J = 0.0, gravity_J = 0.0, stored_J = 0.0;  // changes since the start
  double dissipated_J = 0.0, ram_work_J = 0.0;              // since the start
  double books_error_J() const {
    return ram_work_J - (kinetic_J + gravity_J + stored_J + dissipated_J);
  }
};

struct ElbowRun {
  std::vector<ElbowSample> samples;
  double ram_throughput_J = 0.0;  // integral of |ram power|: the scale of the books
  double worst_books_error_J = 0.0;
  int newton_iterations = 0, steps = 0;
  int fresh_jacobians = 0;  // Newton matrices formed (the rest reused one: numerics/newmark.hpp)
  int triceps_element = -1;
};

// Throws NumericalError naming the time where a step does not converge.
ElbowRun run_elbow_protocol(const ElbowModel& model);

}  // namespace jointload::upperlimb
