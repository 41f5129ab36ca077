#pragma once
// Static equilibrium of the 2-D forward knee model (conventions: lowerlimb/forward_knee_model.hpp)
// under its ligaments alone, no load: the start of a run whose ligaments carry an initial strain.
//
// The report starts at rest with every ligament at its slack length (zero initial strain, so the
// start pose of the given contact abscissae is an equilibrium with N = 0). With an initial strain
// eps_j (LigamentSpring::initial_strain, strain at the given start pose: l = L_start / (1 + eps))
// the ligaments pull in that pose and the tibia is not in equilibrium there. The report is silent
// on what a run should then start from (its p. 133 asks for the sensitivity to initial strain);
// jointload starts from the static equilibrium nearest the given pose, found here: the rows of
// KneeContactSystem at qd = qdd = 0 and no pulse (three balance rows, two compatibility rows, the
// colinearity row) solved for (x0, y0, alpha, xc, x'c, N). First the ligaments' elastic energy
// is minimised over the contact abscissae (xc, x'c), the pose following from compatibility and
// colinearity, by Ceres' L-BFGS with the exact gradient (a minimum is a STABLE equilibrium, the
// one the knee settles into); then N from the balance along the contact normal, and
// Levenberg-Marquardt with the exact Jacobian (ceres::Jet) on all six rows and a few Newton steps
// polish it to rounding. The pulse then acts from that state, at rest, with consistent
// accelerations (qdd = 0, the pulse being 0 at t = 0). With fewer than two ligaments taut at the
// minimum the equilibrium is not unique (the knee is free to roll where all are slack): the first
// minimum found is taken.
#include <string>

#include "lowerlimb/forward_knee_model.hpp"

namespace jointload::lowerlimb {

struct StaticStart {
  KneePose pose;
  double contact_N = 0.0;  // N in the equilibrium (> 0: the ligaments press the tibia on)
  int iterations = 0;
  double force_residual_N = 0.0;  // largest balance residual left (N, N m)
};

// Throws NumericalError naming `source` when no equilibrium is found from `guess` within 200
// iterations (rows 0-2 to 1e-9 of the largest ligament tension, 1e-9 N at least; rows 3-5 to
// 1e-13 m), or when the equilibrium would have the contact pull (N < 0).
StaticStart static_equilibrium(const ForwardKneeModel& model, const KneePose& guess,
                               const std::string& source);

}  // namespace jointload::lowerlimb
