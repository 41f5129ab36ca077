#pragma once
// Newmark time integration of a differential-algebraic system, with Newton-Raphson on every step.
//
// The system has n dynamic coordinates q (second order in time) and m algebraic unknowns lambda
// (constraint coordinates, constraint forces: anything without a time derivative). The user
// writes ONE residual, templated on the scalar type so that forward-mode automatic
// differentiation (ceres::Jet) gives its exact Jacobian:
//
//   struct MySystem {
//     static constexpr int kDynamic = n, kAlgebraic = m;
//     template <class T>
//     void residual(const Eigen::Matrix<T, n, 1>& q, const Eigen::Matrix<T, n, 1>& qd,
//                   const Eigen::Matrix<T, n, 1>& qdd, const Eigen::Matrix<T, m, 1>& lambda,
//                   double t, Eigen::Matrix<T, n + m, 1>& r) const;   // R(q, qd, qdd, lambda, t)
//     Eigen::Matrix<double, n + m, 1> unknown_scale() const;   // typical |q|, |lambda| (> 0)
//     Eigen::Matrix<double, n + m, 1> residual_scale() const;  // typical size of each row (> 0)
//   };
// Optionally the system computes the Newton Jacobian itself (e.g. with smaller Jets where parts
// of the residual depend on q only), used instead of the Jet<n + m> pass of `residual`:
//     void residual_jacobian(q, qd, qdd, lambda, double c_v, double c_a, double t, r, J) const;
//   (double vectors; J = dR/dq + c_v dR/dqd + c_a dR/dqdd in the q columns, dR/dlambda after).
//
// Newmark operators (Bathe & Wilson 1976; beta = 1/4, gamma = 1/2 is the constant-average-
// acceleration or trapezoidal rule, unconditionally stable and second order, no numerical damping):
//   qdd_{k+1} = (q_{k+1} - q_k - dt qd_k - dt^2 (1/2 - beta) qdd_k) / (beta dt^2)
//   qd_{k+1}  = qd_k + dt ((1 - gamma) qdd_k + gamma qdd_{k+1})
// so the unknowns of a step are u = (q_{k+1}, lambda_{k+1}) only, and R(u) = 0 is solved by
// Newton-Raphson with the Jacobian dR/du = dR/dq + gamma/(beta dt) dR/dqd + 1/(beta dt^2) dR/dqdd
// (columns of q) and dR/dlambda, obtained in one Jet<double, n + m> evaluation.
//
// Generalized-alpha (Chung & Hulbert 1993, in the form of Arnold & Bruls 2007 for constrained
// systems; alpha_m = alpha_f = 0 is the Newmark rule above): the residual is still solved at
// t_{k+1} with the true acceleration, and the Newmark operators act on a pseudo-acceleration a,
//   q_{k+1}  = q_k + dt qd_k + dt^2 ((1/2 - beta) a_k + beta a_{k+1})
//   qd_{k+1} = qd_k + dt ((1 - gamma) a_k + gamma a_{k+1})
//   (1 - alpha_m) a_{k+1} + alpha_m a_k = (1 - alpha_f) qdd_{k+1} + alpha_f qdd_k,  a_0 = qdd_0,
// all linear in q_{k+1}, so a step has the same unknowns and Newton matrix structure. With
// gamma = 1/2 + alpha_f - alpha_m it is second order; generalized_alpha(rho_inf) picks the
// parameters with spectral radius rho_inf at infinite frequency (1: no damping, the trapezoidal
// rule; 0: the highest modes annihilated in one step) and minimal low-frequency damping;
// hht_alpha(alpha) is the HHT-like member alpha_m = 0. Use them where the trapezoidal rule's
// undamped step-to-step oscillation of constraint forces (period two steps, from a constraint
// residual, an inconsistent start or a kink in the load) must die out.
//
// Convergence (Engin & Moeinzadeh 1982 accept a step when every increment is <= 0.01 % of the
// variable): |du_i| <= increment_tolerance * max(|u_i|, unknown_scale_i) for every i; then chord
// corrections with the same factorisation while they halve the residual (none below
// kPolishedFloor of the floor), and the residual at the accepted point must be
// |R_i| <= max(residual_tolerance * residual_scale_i, floor_i). floor_i is the rounding floor of
// row i, kRoundingFloor machine epsilons of the size of its terms (sum_j |dR_i/du_j|
// max(|u_j|, scale_j)); a residual at its floor everywhere is accepted at once (nothing is left to
// improve; the inertia terms grow as 1/dt^2, so a fixed absolute threshold can be unattainable).
// Index-3 constraints (position-level, as in the knee model): an algebraic force multiplier
// reacts to a constraint residual eps with about M 4 eps / dt^2 and the trapezoidal rule never
// damps it (it grows into a period-2-steps oscillation), so give constraint rows a residual_scale
// far below their rounding floor: they are then always solved to rounding. The Newton matrix is
// row- and column-equilibrated before its LU factorisation; a smallest-to-largest pivot ratio
// below kSingularPivotRatio counts as singular.
//
// Reusing the Newton matrix (optional: pass a NewmarkJacobianCache to newmark_step): the
// last Newton matrix is kept (as its inverse), and a later step of the same length first tries
// chord corrections with it (a plain residual and a matrix-vector product each, no Jacobian).
// The step is accepted by the same tests as Newton's, and only when every row's residual reaches
// its rounding floor or the tolerances with a small last increment, then polished the same way;
// when a correction does not shrink the residual by kReuseContraction, Newton with a fresh
// Jacobian takes over from there (and refreshes the cache). The converged point agrees with
// Newton's to rounding-level differences (ten digits on the pendulum test); only the work
// differs.
//
// Failure handling: when Newton does not converge (iteration limit, singular matrix, non-finite
// numbers) the step is retried as two half steps, recursively up to max_halvings levels. If that
// fails too, the step returns a status naming the reason, the time reached and the last converged
// state; the caller's state is left at the last converged step (an unconverged iterate is never
// committed). Allocation-free: everything is fixed-size.
#include <ceres/jet.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

namespace jointload::numerics {

struct NewmarkOptions {
  double beta = 0.25;
  double gamma = 0.5;
  double alpha_m = 0.0;  // generalized-alpha weights (0, 0: Newmark)
  double alpha_f = 0.0;
  double increment_tolerance = 1e-4;  // relative, 0.01 % as in the report
  double residual_tolerance = 1e-6;   // in units of residual_scale()
  int max_iterations = 100;           // Newton iterations per (sub)step
  int max_halvings = 6;               // step halving depth when Newton fails
};

// Generalized-alpha with spectral radius rho_inf in [0, 1] at infinite frequency:
// alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1), gamma = 1/2 + alpha_f - alpha_m,
// beta = (gamma + 1/2)^2 / 4 (Chung & Hulbert 1993). Tolerances as in `base`.
NewmarkOptions generalized_alpha(double rho_infinity, NewmarkOptions base = {});
// HHT-like: alpha_m = 0, alpha_f = alpha in [0, 1/3], gamma = 1/2 + alpha, beta = (1 + alpha)^2/4.
NewmarkOptions hht_alpha(double alpha, NewmarkOptions base = {});

enum class StepStatus { Converged, IterationLimit, Singular, NotFinite };
const char* describe(StepStatus status);

inline constexpr double kSingularPivotRatio = 1e-13;
inline constexpr double kRoundingFloor = 64.0;  // machine epsilons, see above
inline constexpr int kMaxChordSteps = 4;
inline constexpr double kPolishedFloor = 1.0 / 32.0;  // of the rounding floor: 2 epsilons
inline constexpr int kMaxReusedCorrections = 6;       // with a kept Newton matrix, before Newton
// A reused-matrix correction must shrink the residual this much, else the matrix is refreshed
// (a looser bound keeps old matrices longer and needs more corrections; on the knee model the
// work is about equal for 0.01 and 0.03, 6 % more at 0.1 and 16 % more at 0.003).
inline constexpr double kReuseContraction = 0.01;

template <int N, int M>
struct NewmarkState {
  using DynamicVector = Eigen::Matrix<double, N, 1>;
  using AlgebraicVector = Eigen::Matrix<double, M, 1>;
  double t = 0.0;
  DynamicVector q = DynamicVector::Zero();
  DynamicVector qd = DynamicVector::Zero();
  DynamicVector qdd = DynamicVector::Zero();
  AlgebraicVector lambda = AlgebraicVector::Zero();
  // d lambda / dt over the last step, for the predictor (zero: none yet; reset it where lambda
  // jumps or changes meaning).
  AlgebraicVector lambda_rate = AlgebraicVector::Zero();
  // Generalized-alpha pseudo-acceleration a (NaN: not started, a = qdd; reset it to NaN where
  // qdd is set from outside). Unused by the plain Newmark rule.
  DynamicVector a = DynamicVector::Constant(std::numeric_limits<double>::quiet_NaN());
};

// Factorised, equilibrated Newton matrix of the last Newton iteration (see above).
template <int N, int M>
struct NewmarkJacobianCache {
  using Matrix = Eigen::Matrix<double, N + M, N + M>;
  using Vector = Eigen::Matrix<double, N + M, 1>;
  bool valid = false;
  double dt = 0.0;  // step length it was formed for (the inertia columns scale with 1/dt^2)
  // (dR/du)^-1 = C (R J C)^-1 R from the equilibrated factorisation: a correction is then one
  // matrix-vector product (the reused matrix is only a chord approximation anyway).
  Matrix inverse = Matrix::Zero();
  Matrix magnitude = Matrix::Zero();  // |dR/du| before equilibration (rounding floors)
};

template <int N, int M>
struct NewmarkStepReport {
  StepStatus status = StepStatus::Converged;
  int iterations = 0;                 // corrections (Newton or reused-matrix), over the substeps
  int jacobians = 0;                  // Jacobian evaluations and factorisations among them
  int halvings = 0;                   // deepest halving level used (0: the step went through whole)
  double failed_at = 0;               // on failure: end time of the (sub)step that did not converge
  NewmarkState<N, M> last_converged;  // on failure: the state the failing substep started from
  bool ok() const { return status == StepStatus::Converged; }
};

// Newmark-operator view of one step: from the converged state `from` over dt.
template <int N>
struct NewmarkOperators {
  // qdd = c_a q - qdd_offset, qd = c_v q - qd_offset, a = c_pseudo q - a_offset.
  Eigen::Matrix<double, N, 1> qdd_offset, qd_offset, a_offset;
  double c_a = 0.0, c_v = 0.0, c_pseudo = 0.0;

  template <int M>
  NewmarkOperators(const NewmarkState<N, M>& from, double dt, const NewmarkOptions& o) {
    const bool plain = o.alpha_m == 0.0 && o.alpha_f == 0.0;  // a = qdd throughout
    const Eigen::Matrix<double, N, 1>& a_k = plain || !from.a.allFinite() ? from.qdd : from.a;
    c_pseudo = 1.0 / (o.beta * dt * dt);
    c_v = o.gamma / (o.beta * dt);
    a_offset = c_pseudo * (from.q + dt * from.qd + dt * dt * (0.5 - o.beta) * a_k);
    // qd = qd_k + dt (1 - gamma) a_k + dt gamma (c_pseudo q - a_offset)
    qd_offset = -(from.qd + dt * (1.0 - o.gamma) * a_k) + dt * o.gamma * a_offset;
    // qdd = ((1 - alpha_m) a + alpha_m a_k - alpha_f qdd_k) / (1 - alpha_f)
    const double weight = (1.0 - o.alpha_m) / (1.0 - o.alpha_f);
    c_a = weight * c_pseudo;
    qdd_offset = weight * a_offset - (o.alpha_m * a_k - o.alpha_f * from.qdd) / (1.0 - o.alpha_f);
  }
};

namespace detail {
// Whether System has the optional residual_jacobian (see the top of this file).
template <class System, class = void>
struct HasResidualJacobian : std::false_type {};
template <class System>
struct HasResidualJacobian<
    System, std::void_t<decltype(std::declval<const System&>().residual_jacobian(
                std::declval<const Eigen::Matrix<double, System::kDynamic, 1>&>(),
                std::declval<const Eigen::Matrix<double, System::kDynamic, 1>&>(),
                std::declval<const Eigen::Matrix<double, System::kDynamic, 1>&>(),
                std::declval<const Eigen::Matrix<double, System::kAlgebraic, 1>&>(), 0.0, 0.0, 0.0,
                std::declval<Eigen::Matrix<double, System::kDynamic + System::kAlgebraic, 1>&>(),
                std::declval<Eigen::Matrix<double, System::kDynamic + System::kAlgebraic,
                                           System::kDynamic + System::kAlgebraic>&>()))>>
    : std::true_type {};
}  // namespace detail

// Residual R(u) of a step and (when jacobian != nullptr) its exact Jacobian dR/du,
// u = (q_{k+1}, lambda_{k+1}). Public so tests can compare it with finite differences.
template <class System>
void newmark_residual(const System& system, const NewmarkOperators<System::kDynamic>& ops, double t,
                      const Eigen::Matrix<double, System::kDynamic + System::kAlgebraic, 1>& u,
                      Eigen::Matrix<double, System::kDynamic + System::kAlgebraic, 1>& r,
                      Eigen::Matrix<double, System::kDynamic + System::kAlgebraic,
                                    System::kDynamic + System::kAlgebraic>* jacobian) {
  constexpr int n = System::kDynamic;
  constexpr int m = System::kAlgebraic;
  constexpr int nm = n + m;
  if (!jacobian) {
    const Eigen::Matrix<double, n, 1> q = u.template head<n>();
    const Eigen::Matrix<double, n, 1> qdd = ops.c_a * q - ops.qdd_offset;
    const Eigen::Matrix<double, n, 1> qd = ops.c_v * q - ops.qd_offset;
    const Eigen::Matrix<double, m, 1> lambda = u.template tail<m>();
    system.residual(q, qd, qdd, lambda, t, r);
    return;
  }
  if constexpr (detail::HasResidualJacobian<System>::value) {
    const Eigen::Matrix<double, n, 1> q = u.template head<n>();
    const Eigen::Matrix<double, n, 1> qdd = ops.c_a * q - ops.qdd_offset;
    const Eigen::Matrix<double, n, 1> qd = ops.c_v * q - ops.qd_offset;
    const Eigen::Matrix<double, m, 1> lambda = u.template tail<m>();
    system.residual_jacobian(q, qd, qdd, lambda, ops.c_v, ops.c_a, t, r, *jacobian);
    return;
  }
  using Jet = ceres::Jet<double, nm>;
  Eigen::Matrix<Jet, n, 1> q, qd, qdd;
  Eigen::Matrix<Jet, m, 1> lambda;
  for (int i = 0; i < n; ++i) {
    q[i] = Jet(u[i], i);
    qdd[i] = Jet(ops.c_a * u[i] - ops.qdd_offset[i]);
    qdd[i].v[i] = ops.c_a;
    qd[i] = Jet(ops.c_v * u[i] - ops.qd_offset[i]);
    qd[i].v[i] = ops.c_v;
  }
  for (int i = 0; i < m; ++i) lambda[i] = Jet(u[n + i], n + i);
  Eigen::Matrix<Jet, nm, 1> rj;
  system.residual(q, qd, qdd, lambda, t, rj);
  for (int i = 0; i < nm; ++i) {
    r[i] = rj[i].a;
    jacobian->row(i) = rj[i].v.transpose();
  }
}

namespace detail {

template <class Vector>
bool all_finite(const Vector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// One Newton solve of one step of size dt from `from`; writes `to` only on convergence.
template <class System>
StepStatus newton_step(const System& system, const NewmarkOptions& options,
                       const NewmarkState<System::kDynamic, System::kAlgebraic>& from, double dt,
                       NewmarkState<System::kDynamic, System::kAlgebraic>& to, int& iterations,
                       int& jacobians,
                       NewmarkJacobianCache<System::kDynamic, System::kAlgebraic>* cache) {
  constexpr int n = System::kDynamic;
  constexpr int m = System::kAlgebraic;
  constexpr int nm = n + m;
  using Vector = Eigen::Matrix<double, nm, 1>;
  using Matrix = Eigen::Matrix<double, nm, nm>;
  const NewmarkOperators<n> ops(from, dt, options);
  const double t = from.t + dt;
  const Vector unknown_scale = system.unknown_scale();
  const Vector residual_scale = system.residual_scale();

  // Predictor: constant acceleration for q, the last step's rate for lambda (one Newton
  // iteration fewer where the constraint forces change steadily).
  Vector u;
  u.template head<n>() = from.q + dt * from.qd + 0.5 * dt * dt * from.qdd;
  u.template tail<m>() = from.lambda + dt * from.lambda_rate;

  Vector r, noise_floor, row_scale, column_scale;
  Matrix jacobian;
  const auto accept = [&]() {
    to.t = t;
    to.q = u.template head<n>();
    to.qdd = ops.c_a * to.q - ops.qdd_offset;
    to.qd = ops.c_v * to.q - ops.qd_offset;
    to.lambda = u.template tail<m>();
    to.lambda_rate = (to.lambda - from.lambda) / dt;
    to.a = ops.c_pseudo * to.q - ops.a_offset;
    return StepStatus::Converged;
  };
  const auto residual_ok = [&]() {
    return (r.cwiseAbs().array() <=
            (options.residual_tolerance * residual_scale).cwiseMax(noise_floor).array())
        .all();
  };
  const auto small = [&](const Vector& du) {
    for (int i = 0; i < nm; ++i)
      if (std::abs(du[i]) >
          options.increment_tolerance * std::max(std::abs(u[i]), unknown_scale[i]))
        return false;
    return true;
  };
  iterations = 0;
  jacobians = 0;
  // Chord corrections with one factorisation while they halve the residual (so that constraint
  // rows end at rounding rather than at the tolerance); keeps the better point when they stall.
  const auto polish = [&](const auto& correct, double size) {
    // Below a few epsilons of the row's terms a chord cannot halve the residual any more.
    for (int chord = 0; chord < kMaxChordSteps && size > kPolishedFloor; ++chord) {
      const Vector before = u, r_before = r;
      u += correct();
      newmark_residual(system, ops, t, u, r, nullptr);
      if (!all_finite(r)) return false;
      const double next_size = r.cwiseQuotient(noise_floor).cwiseAbs().maxCoeff();
      if (!(next_size < 0.5 * size)) {  // stagnated at rounding: keep the better point
        if (!(next_size <= size)) {
          u = before;
          r = r_before;
        }
        break;
      }
      size = next_size;
    }
    return true;
  };
  if (cache && cache->valid && std::abs(dt - cache->dt) <= 1e-9 * cache->dt) {
    // Chord corrections with the kept matrix; Newton below takes over when they stall.
    const auto reused_correction = [&]() -> Vector { return -(cache->inverse * r); };
    double previous_size = std::numeric_limits<double>::infinity();
    bool small_increment = false;
    for (int chord = 0; chord < kMaxReusedCorrections && iterations < options.max_iterations;
         ++chord) {
      newmark_residual(system, ops, t, u, r, nullptr);
      if (!all_finite(r)) break;
      noise_floor = kRoundingFloor * std::numeric_limits<double>::epsilon() *
                    (cache->magnitude * u.cwiseAbs().cwiseMax(unknown_scale));
      const double size = r.cwiseQuotient(noise_floor).cwiseAbs().maxCoeff();
      if (size <= 1.0 || (small_increment && residual_ok())) {  // as Newton's acceptance
        if (polish(reused_correction, size) && residual_ok()) return accept();
        break;
      }
      if (!(size < kReuseContraction * previous_size)) break;
      previous_size = size;
      const Vector du = reused_correction();
      if (!all_finite(du)) break;
      u += du;
      ++iterations;
      small_increment = small(du);
    }
    if (!all_finite(u)) {
      u.template head<n>() = from.q + dt * from.qd + 0.5 * dt * dt * from.qdd;
      u.template tail<m>() = from.lambda + dt * from.lambda_rate;
    }
  }
  for (int iteration = 1 + iterations; iteration <= options.max_iterations; ++iteration) {
    newmark_residual(system, ops, t, u, r, &jacobian);
    ++jacobians;
    if (!all_finite(r) || !all_finite(jacobian.reshaped())) return StepStatus::NotFinite;
    if (cache) cache->magnitude = jacobian.cwiseAbs();
    noise_floor = kRoundingFloor * std::numeric_limits<double>::epsilon() *
                  (jacobian.cwiseAbs() * u.cwiseAbs().cwiseMax(unknown_scale));
    if ((r.array() == 0.0).all()) return accept();  // an exact predictor (e.g. at rest)
    iterations = iteration;
    // Row, then column equilibration, then LU with partial pivoting and a condition check.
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
    // Pivot ratio of the equilibrated factorisation: a cheap stand-in for rcond() (whose L1
    // estimate would cost as much as the whole residual evaluation).
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() >= kSingularPivotRatio * pivots.maxCoeff())) {
      if (cache) cache->valid = false;
      return StepStatus::Singular;
    }
    if (cache) {
      cache->valid = true;
      cache->dt = dt;
      cache->inverse = column_scale.asDiagonal() * lu.inverse() * row_scale.asDiagonal();
    }
    const auto correction = [&]() -> Vector {
      return -(lu.solve(r.cwiseProduct(row_scale))).cwiseProduct(column_scale);
    };
    const Vector du = correction();
    if (!all_finite(du)) return StepStatus::NotFinite;
    u += du;
    const bool small_increment = small(du);
    newmark_residual(system, ops, t, u, r, nullptr);
    if (!all_finite(r)) return StepStatus::NotFinite;
    double size = r.cwiseQuotient(noise_floor).cwiseAbs().maxCoeff();
    if (!small_increment && size > 1.0) continue;
    // Converged (increments small, or residual at its rounding floor where the increments of an
    // ill-scaled unknown can no longer shrink): polish.
    if (!polish(correction, size)) return StepStatus::NotFinite;
    if (residual_ok()) return accept();
  }
  return StepStatus::IterationLimit;
}

template <class System>
void halving_step(const System& system, const NewmarkOptions& options,
                  NewmarkState<System::kDynamic, System::kAlgebraic>& state, double dt, int depth,
                  NewmarkStepReport<System::kDynamic, System::kAlgebraic>& report,
                  NewmarkJacobianCache<System::kDynamic, System::kAlgebraic>* cache) {
  NewmarkState<System::kDynamic, System::kAlgebraic> next;
  int iterations = 0, jacobians = 0;
  const StepStatus status =
      newton_step(system, options, state, dt, next, iterations, jacobians, cache);
  report.iterations += iterations;
  report.jacobians += jacobians;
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
  NewmarkState<System::kDynamic, System::kAlgebraic> trial = state;
  halving_step(system, options, trial, 0.5 * dt, depth + 1, report, cache);
  if (!report.ok()) return;
  halving_step(system, options, trial, end - trial.t, depth + 1, report, cache);
  if (!report.ok()) return;
  state = trial;
}

}  // namespace detail

// Advances `state` by dt (halving the step when Newton fails). On failure `state` is unchanged
// and the report says why, when, and from which converged state. `cache` (optional, one per
// system and step length) lets a step reuse the last Newton matrix (see above).
template <class System>
NewmarkStepReport<System::kDynamic, System::kAlgebraic> newmark_step(
    const System& system, const NewmarkOptions& options,
    NewmarkState<System::kDynamic, System::kAlgebraic>& state, double dt,
    NewmarkJacobianCache<System::kDynamic, System::kAlgebraic>* cache = nullptr) {
  NewmarkStepReport<System::kDynamic, System::kAlgebraic> report;
  NewmarkState<System::kDynamic, System::kAlgebraic> trial = state;
  detail::halving_step(system, options, trial, dt, 0, report, cache);
  if (report.ok()) state = trial;
  return report;
}

// Throws std::invalid_argument naming the option when an option is out of range
// (beta outside (0, 1], gamma outside [1/2, 3/2], alpha_f outside [0, 1/2], alpha_m outside [-1,
// alpha_f], tolerances
// <= 0, iteration limit < 1, halvings < 0).
void validate(const NewmarkOptions& options);

}  // namespace jointload::numerics
