#pragma once
// Generalized-alpha time integration (Chung & Hulbert 1993) of the same differential-algebraic
// systems as numerics/newmark.hpp (same System concept: one residual R(q, qd, qdd, lambda, t)
// templated for ceres::Jet), in the form of Arnold & Bruls 2007 ("Convergence of the
// generalized-alpha scheme for constrained mechanical systems", Multibody Syst Dyn 18:185-202),
// which keeps second order for index-3 constraints and damps the step-to-step oscillation of the
// multipliers that the trapezoidal rule leaves undamped.
//
// Per step, with the pseudo-acceleration a (a_0 = qdd_0):
//   (1 - alpha_m) a_{k+1} + alpha_m a_k = (1 - alpha_f) qdd_{k+1} + alpha_f qdd_k
//   q_{k+1}  = q_k + dt qd_k + dt^2 (1/2 - beta) a_k + dt^2 beta a_{k+1}
//   qd_{k+1} = qd_k + dt (1 - gamma) a_k + dt gamma a_{k+1}
//   R(q_{k+1}, qd_{k+1}, qdd_{k+1}, lambda_{k+1}, t_{k+1}) = 0
// All of a, qd, qdd are affine in q_{k+1}, so the unknowns are (q_{k+1}, lambda_{k+1}) and Newton
// uses the exact Jacobian dR/dq + c_v dR/dqd + c_a dR/dqdd (one Jet evaluation).
// Parameters from the spectral radius at infinite frequency rho_inf in [0, 1]:
//   alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1), gamma = 1/2 + alpha_f - alpha_m,
//   beta = (gamma + 1/2)^2 / 4.
// rho_inf = 1 is the trapezoidal rule (no damping); 0.8-0.9 damps the highest frequencies, with
// little effect on the resolved motion.
//
// Newton, convergence test, step halving and failure status as numerics/newmark.hpp (its
// NewmarkOptions tolerances and limits are reused; beta and gamma there are ignored).
#include <ceres/jet.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "numerics/newmark.hpp"

namespace jointload::numerics {

struct GeneralizedAlphaParameters {
  double alpha_m = 0.0, alpha_f = 0.0, beta = 0.25, gamma = 0.5;
};
// Throws std::invalid_argument unless 0 <= rho_inf <= 1.
GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf);

template <int N, int M>
struct GeneralizedAlphaState {
  double t = 0.0;
  Eigen::Matrix<double, N, 1> q = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> qd = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> qdd = Eigen::Matrix<double, N, 1>::Zero();  // start: consistent
  Eigen::Matrix<double, N, 1> a = Eigen::Matrix<double, N, 1>::Zero();    // start: = qdd
  Eigen::Matrix<double, M, 1> lambda = Eigen::Matrix<double, M, 1>::Zero();
};

template <int N, int M>
struct GeneralizedAlphaReport {
  StepStatus status = StepStatus::Converged;
  int iterations = 0;
  int halvings = 0;
  double failed_at = 0.0;
  GeneralizedAlphaState<N, M> last_converged;
  bool ok() const { return status == StepStatus::Converged; }
};

namespace detail {

// a = c_a q - a_offset, qd = c_v q - qd_offset, qdd = c_a' q - qdd_offset (c_a' = c_a s).
template <int N>
struct AlphaOperators {
  double c_a = 0, c_v = 0, c_qdd = 0;
  Eigen::Matrix<double, N, 1> a_offset, qd_offset, qdd_offset;
  template <int M>
  AlphaOperators(const GeneralizedAlphaState<N, M>& from, double dt,
                 const GeneralizedAlphaParameters& p) {
    c_a = 1.0 / (p.beta * dt * dt);
    a_offset = c_a * (from.q + dt * from.qd + dt * dt * (0.5 - p.beta) * from.a);
    c_v = dt * p.gamma * c_a;
    qd_offset = -(from.qd + dt * (1.0 - p.gamma) * from.a) + dt * p.gamma * a_offset;
    const double s = (1.0 - p.alpha_m) / (1.0 - p.alpha_f);
    c_qdd = s * c_a;
    qdd_offset = s * a_offset - (p.alpha_m * from.a - p.alpha_f * from.qdd) / (1.0 - p.alpha_f);
  }
};

template <class System>
void alpha_residual(const System& system, const AlphaOperators<System::kDynamic>& ops, double t,
                    const Eigen::Matrix<double, System::kDynamic + System::kAlgebraic, 1>& u,
                    Eigen::Matrix<double, System::kDynamic + System::kAlgebraic, 1>& r,
                    Eigen::Matrix<double, System::kDynamic + System::kAlgebraic,
                                  System::kDynamic + System::kAlgebraic>* jacobian) {
  constexpr int n = System::kDynamic, m = System::kAlgebraic, nm = n + m;
  if (!jacobian) {
    const Eigen::Matrix<double, n, 1> q = u.template head<n>();
    const Eigen::Matrix<double, n, 1> qd = ops.c_v * q - ops.qd_offset;
    const Eigen::Matrix<double, n, 1> qdd = ops.c_qdd * q - ops.qdd_offset;
    const Eigen::Matrix<double, m, 1> lambda = u.template tail<m>();
    system.residual(q, qd, qdd, lambda, t, r);
    return;
  }
  using Jet = ceres::Jet<double, nm>;
  Eigen::Matrix<Jet, n, 1> q, qd, qdd;
  Eigen::Matrix<Jet, m, 1> lambda;
  for (int i = 0; i < n; ++i) {
    q[i] = Jet(u[i], i);
    qd[i] = Jet(ops.c_v * u[i] - ops.qd_offset[i]);
    qd[i].v[i] = ops.c_v;
    qdd[i] = Jet(ops.c_qdd * u[i] - ops.qdd_offset[i]);
    qdd[i].v[i] = ops.c_qdd;
  }
  for (int i = 0; i < m; ++i) lambda[i] = Jet(u[n + i], n + i);
  Eigen::Matrix<Jet, nm, 1> rj;
  system.residual(q, qd, qdd, lambda, t, rj);
  for (int i = 0; i < nm; ++i) {
    r[i] = rj[i].a;
    jacobian->row(i) = rj[i].v.transpose();
  }
}

template <class System>
StepStatus alpha_newton_step(
    const System& system, const NewmarkOptions& options, const GeneralizedAlphaParameters& p,
    const GeneralizedAlphaState<System::kDynamic, System::kAlgebraic>& from, double dt,
    GeneralizedAlphaState<System::kDynamic, System::kAlgebraic>& to, int& iterations) {
  constexpr int n = System::kDynamic, m = System::kAlgebraic, nm = n + m;
  using Vector = Eigen::Matrix<double, nm, 1>;
  using Matrix = Eigen::Matrix<double, nm, nm>;
  const AlphaOperators<n> ops(from, dt, p);
  const double t = from.t + dt;
  const Vector unknown_scale = system.unknown_scale();
  const Vector residual_scale = system.residual_scale();
  Vector u;
  u.template head<n>() = from.q + dt * from.qd + 0.5 * dt * dt * from.qdd;
  u.template tail<m>() = from.lambda;
  Vector r, floor, row_scale, column_scale;
  Matrix jacobian;
  const auto accept = [&]() {
    to.t = t;
    to.q = u.template head<n>();
    to.a = ops.c_a * to.q - ops.a_offset;
    to.qd = ops.c_v * to.q - ops.qd_offset;
    to.qdd = ops.c_qdd * to.q - ops.qdd_offset;
    to.lambda = u.template tail<m>();
    return StepStatus::Converged;
  };
  iterations = 0;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    alpha_residual(system, ops, t, u, r, &jacobian);
    if (!all_finite(r) || !all_finite(jacobian.reshaped())) return StepStatus::NotFinite;
    floor = kRoundingFloor * std::numeric_limits<double>::epsilon() *
            (jacobian.cwiseAbs() * u.cwiseAbs().cwiseMax(unknown_scale));
    if ((r.array() == 0.0).all()) return accept();
    iterations = iteration;
    for (int i = 0; i < nm; ++i) {
      const double row_max = jacobian.row(i).cwiseAbs().maxCoeff();
      if (row_max == 0.0) return StepStatus::Singular;
      row_scale[i] = 1.0 / row_max;
      jacobian.row(i) *= row_scale[i];
    }
    for (int j = 0; j < nm; ++j) {
      const double column_max = jacobian.col(j).cwiseAbs().maxCoeff();
      if (column_max == 0.0) return StepStatus::Singular;
      column_scale[j] = 1.0 / column_max;
      jacobian.col(j) *= column_scale[j];
    }
    const Eigen::PartialPivLU<Matrix> lu(jacobian);
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() >= kSingularPivotRatio * pivots.maxCoeff()))
      return StepStatus::Singular;
    const Vector du = -(lu.solve(r.cwiseProduct(row_scale))).cwiseProduct(column_scale);
    if (!all_finite(du)) return StepStatus::NotFinite;
    u += du;
    bool small_increment = true;
    for (int i = 0; i < nm; ++i)
      if (std::abs(du[i]) >
          options.increment_tolerance * std::max(std::abs(u[i]), unknown_scale[i]))
        small_increment = false;
    alpha_residual(system, ops, t, u, r, nullptr);
    if (!all_finite(r)) return StepStatus::NotFinite;
    const double size = r.cwiseQuotient(floor).cwiseAbs().maxCoeff();
    if (!small_increment && size > 1.0) continue;
    if ((r.cwiseAbs().array() <=
         (options.residual_tolerance * residual_scale).cwiseMax(floor).array())
            .all())
      return accept();
  }
  return StepStatus::IterationLimit;
}

template <class System>
void alpha_halving_step(const System& system, const NewmarkOptions& options,
                        const GeneralizedAlphaParameters& p,
                        GeneralizedAlphaState<System::kDynamic, System::kAlgebraic>& state,
                        double dt, int depth,
                        GeneralizedAlphaReport<System::kDynamic, System::kAlgebraic>& report) {
  GeneralizedAlphaState<System::kDynamic, System::kAlgebraic> next;
  int iterations = 0;
  const StepStatus status = alpha_newton_step(system, options, p, state, dt, next, iterations);
  report.iterations += iterations;
  if (status == StepStatus::Converged) {
    state = next;
    return;
  }
  if (depth >= options.max_halvings) {
    report.status = status;
    report.failed_at = state.t + dt;
    report.last_converged = state;
    return;
  }
  report.halvings = std::max(report.halvings, depth + 1);
  const double end = state.t + dt;
  GeneralizedAlphaState<System::kDynamic, System::kAlgebraic> trial = state;
  alpha_halving_step(system, options, p, trial, 0.5 * dt, depth + 1, report);
  if (!report.ok()) return;
  alpha_halving_step(system, options, p, trial, end - trial.t, depth + 1, report);
  if (!report.ok()) return;
  state = trial;
}

}  // namespace detail

// Advances `state` by dt; on failure `state` is unchanged and the report says why, when and from
// which converged state (as numerics::newmark_step).
template <class System>
GeneralizedAlphaReport<System::kDynamic, System::kAlgebraic> generalized_alpha_step(
    const System& system, const NewmarkOptions& options, const GeneralizedAlphaParameters& p,
    GeneralizedAlphaState<System::kDynamic, System::kAlgebraic>& state, double dt) {
  GeneralizedAlphaReport<System::kDynamic, System::kAlgebraic> report;
  GeneralizedAlphaState<System::kDynamic, System::kAlgebraic> trial = state;
  detail::alpha_halving_step(system, options, p, trial, dt, 0, report);
  if (report.ok()) state = trial;
  return report;
}

}  // namespace jointload::numerics
