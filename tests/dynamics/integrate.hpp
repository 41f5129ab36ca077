#pragma once
// Runs a dynamics::ForwardModel from a consistent start with Newmark or generalized-alpha
// (numerics/newmark.hpp).
#include <gtest/gtest.h>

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

}  // namespace jointload::dynamics::testing
