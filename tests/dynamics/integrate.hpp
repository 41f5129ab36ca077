#pragma once
// Runs a dynamics::ForwardModel from a consistent start with Newmark or generalized-alpha
// (numerics/newmark.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_system.hpp"
#include "numerics/newmark.hpp"

// GCC 12 reports the copy of a zero-size fixed Eigen vector (the multipliers of an unconstrained
// model, M = 0) as maybe-uninitialized; there is nothing to initialize.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace jointload::dynamics::testing {

struct RunEnd {
  Eigen::VectorXd q, qd, lambda;
  bool ok = true;
};

using StepHook = std::function<void(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& lambda)>;

// rho_inf < 0: Newmark trapezoidal; else generalized-alpha with that rho_inf.
template <int N, int M>
RunEnd integrate(const ForwardModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                 double dt, int steps, double rho_inf = -1.0, const StepHook& hook = {}) {
  ForwardSystem<N, M> system(model);
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 10.0;
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-12;  // converge to rounding: the tests measure truncation error
  Eigen::VectorXd qdd, lambda;
  accelerations(model, q0, qd0, 0.0, qdd, lambda);
  RunEnd end;
  if (rho_inf >= 0.0) options = numerics::generalized_alpha(rho_inf, options);
  numerics::NewmarkState<N, M> s;
  s.q = q0;
  s.qd = qd0;
  s.qdd = qdd;
  if constexpr (M > 0) s.lambda = lambda;
  for (int k = 0; k < steps; ++k) {
    const auto report = numerics::newmark_step(system, options, s, dt);
    if (!report.ok()) {
      ADD_FAILURE() << (rho_inf < 0.0 ? "Newmark" : "generalized-alpha")
                    << " failed at t = " << report.failed_at << ": "
                    << numerics::describe(report.status);
      end.ok = false;
      break;
    }
    if (hook) hook(s.t, s.q, s.qd, s.lambda);
  }
  end.q = s.q;
  end.qd = s.qd;
  if constexpr (M > 0) end.lambda = s.lambda;  // (GCC warns on copying a 0-size vector)
  return end;
}

// The model drop_on_floor runs: a ball of `mass` on a vertical prismatic slide from ground (its one
// coordinate is the centre height); the caller adds the contact with the floor.
inline BodyId add_ball_on_vertical_slide(ForwardModel& m, double mass) {
  const BodyId ball = m.add_body("ball", mass, Matrix3::Identity() * 2e-6);
  Joint j;
  j.name = "slide";
  j.kind = JointKind::Prismatic;
  j.child = ball;
  j.axis = Vector3::UnitY();
  m.add_joint(j);
  return ball;
}

// A ball on a prismatic slide (one coordinate: its centre height) launched at `v_in` [m/s] down
// onto a floor from height radius + 0.1 mm, run 3 ms in 1 us Newmark steps with the energy books
// kept: kinetic + stored + dissipated (trapezoidal sum of the elements' dissipated power) against
// the launch energy.
struct Bounce {
  bool left = false;         // the ball came back up past its radius
  double v_out = 0.0;        // its speed then [m/s]
  double worst_books = 0.0;  // largest |E + dissipated - E0| [J]
  double e0 = 0.0;           // launch energy [J]
  double dissipated = 0.0;   // by the elements over the whole run [J]
};
inline Bounce drop_on_floor(const ForwardModel& m, double radius, double v_in) {
  Eigen::VectorXd q0(1), qd0(1);
  q0 << radius + 1e-4;
  qd0 << -v_in;
  Bounce b;
  b.e0 = energy(m, q0, qd0).total();
  double last_power = 0.0, last_t = 0.0;
  double& dissipated = b.dissipated;
  const auto hook = [&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd&) {
    const double power = element_books(m, q, qd, t).dissipated_power_W;
    dissipated += 0.5 * (power + last_power) * (t - last_t);
    last_power = power;
    last_t = t;
    b.worst_books = std::max(b.worst_books, std::abs(energy(m, q, qd).total() + dissipated - b.e0));
    if (!b.left && qd[0] > 0.0 && q[0] > radius) {
      b.left = true;
      b.v_out = qd[0];
    }
  };
  // Contact lasts about 3 (m/k)^(2/5) v^(-1/5) = 0.5 ms: 3000 steps of 1 us, 3 ms in all.
  integrate<1, 0>(m, q0, qd0, 1e-6, 3000, -1.0, hook);
  return b;
}

}  // namespace jointload::dynamics::testing
