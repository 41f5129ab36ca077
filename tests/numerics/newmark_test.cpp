// Newmark + Newton-Raphson integrator (kane/newmark.hpp) on small systems with known answers.
#include "numerics/newmark.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace jointload::numerics {
namespace {

// Planar pendulum in Cartesian coordinates, an index-3 DAE like the knee model:
// q = (x, y), lambda = (tension per unit length). m x'' + lambda x = 0, m y'' + lambda y + m g = 0,
// x^2 + y^2 - L^2 = 0.
struct Pendulum {
  static constexpr int kDynamic = 2;
  static constexpr int kAlgebraic = 1;
  double mass = 1.3, length = 0.7, gravity = 9.81;
  bool poison = false;    // residual returns NaN
  bool decouple = false;  // lambda drops out: a singular Newton matrix

  template <class T>
  void residual(const Eigen::Matrix<T, 2, 1>& q, const Eigen::Matrix<T, 2, 1>& /*qd*/,
                const Eigen::Matrix<T, 2, 1>& qdd, const Eigen::Matrix<T, 1, 1>& lambda, double,
                Eigen::Matrix<T, 3, 1>& r) const {
    const T l = decouple ? T(0.0) : lambda[0];
    r[0] = mass * qdd[0] + l * q[0];
    r[1] = mass * qdd[1] + l * q[1] + mass * gravity;
    r[2] = decouple ? T(0.0) * q[0] : q[0] * q[0] + q[1] * q[1] - length * length;
    if (poison) r[0] = r[0] * std::numeric_limits<double>::quiet_NaN();
  }
  Eigen::Vector3d unknown_scale() const { return Eigen::Vector3d(0.1, 0.1, 1.0); }
  Eigen::Vector3d residual_scale() const { return Eigen::Vector3d(1e-6, 1e-6, 1e-15); }
};

NewmarkState<2, 1> pendulum_start(const Pendulum& p, double angle) {
  NewmarkState<2, 1> s;
  s.q << p.length * std::sin(angle), -p.length * std::cos(angle);
  // At rest: the consistent acceleration is tangential g sin(angle), tension m g cos(angle) / L.
  const double tangential = -p.gravity * std::sin(angle);
  s.qdd << tangential * std::cos(angle), tangential * std::sin(angle);
  s.lambda << p.mass * p.gravity * std::cos(angle) / p.length;
  return s;
}

NewmarkState<2, 1> integrate(const Pendulum& p, const NewmarkOptions& o, double dt, double end) {
  NewmarkState<2, 1> s = pendulum_start(p, 0.6);
  const long steps = std::lround(end / dt);
  for (long k = 0; k < steps; ++k) {
    const auto report = newmark_step(p, o, s, dt);
    EXPECT_TRUE(report.ok()) << describe(report.status) << " at " << report.failed_at;
    if (!report.ok()) break;
  }
  return s;
}

double pendulum_energy(const Pendulum& p, const NewmarkState<2, 1>& s) {
  return 0.5 * p.mass * s.qd.squaredNorm() + p.mass * p.gravity * s.q[1];
}

TEST(Newmark, StaysOnTheConstraintAndConservesEnergy) {
  const Pendulum p;
  const NewmarkOptions o;
  NewmarkState<2, 1> s = pendulum_start(p, 0.6);
  const double e0 = pendulum_energy(p, s);
  double worst_energy = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(newmark_step(p, o, s, 1e-3).ok());
    EXPECT_NEAR(s.q.norm(), p.length, 1e-12);
    worst_energy = std::max(worst_energy, std::abs(pendulum_energy(p, s) - e0));
  }
  // Trapezoidal rule: bounded energy error of order dt^2 (no drift), here well under 0.1 %.
  EXPECT_LT(worst_energy, 1e-3 * std::abs(p.mass * p.gravity * p.length));
}

TEST(Newmark, HalvingTheStepDividesTheErrorByFour) {
  const Pendulum p;
  const NewmarkOptions o;
  const double end = 0.8;
  const Eigen::Vector2d reference = integrate(p, o, 1e-4 / 8.0, end).q;
  double previous = 0.0;
  for (double dt : {8e-3, 4e-3, 2e-3, 1e-3}) {
    const double error = (integrate(p, o, dt, end).q - reference).norm();
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.5) << "dt = " << dt;
      EXPECT_LT(previous / error, 4.5) << "dt = " << dt;
    }
    previous = error;
  }
}

TEST(Newmark, ForwardModeJacobianMatchesFiniteDifferences) {
  const Pendulum p;
  const NewmarkOptions o;
  NewmarkState<2, 1> from = pendulum_start(p, 0.4);
  from.qd << 0.3, -0.2;
  const double dt = 2e-3;
  const NewmarkOperators<2> ops(from, dt, o);
  Eigen::Vector3d u(from.q[0] + 0.001, from.q[1] - 0.002, from.lambda[0] * 1.1);
  Eigen::Vector3d r;
  Eigen::Matrix3d jacobian;
  newmark_residual(p, ops, dt, u, r, &jacobian);
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(u[j]));
    Eigen::Vector3d plus = u, minus = u, r_plus, r_minus;
    plus[j] += h;
    minus[j] -= h;
    newmark_residual(p, ops, dt, plus, r_plus, nullptr);
    newmark_residual(p, ops, dt, minus, r_minus, nullptr);
    const Eigen::Vector3d column = (r_plus - r_minus) / (2.0 * h);
    EXPECT_LT((column - jacobian.col(j)).norm(), 1e-6 * (1.0 + column.norm())) << "column " << j;
  }
}

TEST(Newmark, NonConvergenceReportsTimeAndLastConvergedState) {
  const Pendulum p;
  NewmarkOptions o;
  o.max_iterations = 1;
  o.max_halvings = 0;
  NewmarkState<2, 1> s = pendulum_start(p, 0.6);
  ASSERT_TRUE(newmark_step(p, NewmarkOptions{}, s, 0.05).ok());  // move off the start
  const NewmarkState<2, 1> before = s;
  const auto report = newmark_step(p, o, s, 0.05);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.status, StepStatus::IterationLimit);
  EXPECT_DOUBLE_EQ(report.failed_at, before.t + 0.05);
  EXPECT_EQ(report.last_converged.q, before.q);
  EXPECT_EQ(s.q, before.q);  // the caller's state is not touched by a failed step
  EXPECT_EQ(s.t, before.t);
}

TEST(Newmark, StepHalvingRescuesAStepTooLongForNewton) {
  const Pendulum p;
  NewmarkOptions o;
  o.max_iterations = 3;
  NewmarkState<2, 1> s = pendulum_start(p, 1.2);
  NewmarkOptions no_halving = o;
  no_halving.max_halvings = 0;
  NewmarkState<2, 1> untouched = s;
  ASSERT_FALSE(newmark_step(p, no_halving, untouched, 0.3).ok());  // too long for 3 iterations
  const auto report = newmark_step(p, o, s, 0.3);
  ASSERT_TRUE(report.ok()) << describe(report.status);
  EXPECT_GT(report.halvings, 0);
  EXPECT_DOUBLE_EQ(s.t, 0.3);
  EXPECT_NEAR(s.q.norm(), p.length, 1e-12);
}

TEST(Newmark, SingularAndNonFiniteSystemsAreReported) {
  Pendulum singular;
  singular.decouple = true;
  NewmarkOptions o;
  o.max_halvings = 1;
  NewmarkState<2, 1> s = pendulum_start(singular, 0.6);
  EXPECT_EQ(newmark_step(singular, o, s, 1e-3).status, StepStatus::Singular);
  Pendulum poisoned;
  poisoned.poison = true;
  s = pendulum_start(poisoned, 0.6);
  EXPECT_EQ(newmark_step(poisoned, o, s, 1e-3).status, StepStatus::NotFinite);
}

TEST(Newmark, OptionsAreValidated) {
  NewmarkOptions o;
  EXPECT_NO_THROW(validate(o));
  o.gamma = 0.4;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = NewmarkOptions{};
  o.max_iterations = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = NewmarkOptions{};
  o.increment_tolerance = 0.0;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

// Two uncoupled linear oscillators q_i'' + w_i^2 q_i = 0 (and a trivial algebraic unknown, so the
// system has the DAE shape): closed form q_i = cos(w_i t) from q = 1 at rest.
struct Oscillators {
  static constexpr int kDynamic = 2;
  static constexpr int kAlgebraic = 1;
  double w1 = 2.0, w2 = 3.0;
  template <class T>
  void residual(const Eigen::Matrix<T, 2, 1>& q, const Eigen::Matrix<T, 2, 1>& /*qd*/,
                const Eigen::Matrix<T, 2, 1>& qdd, const Eigen::Matrix<T, 1, 1>& lambda, double,
                Eigen::Matrix<T, 3, 1>& r) const {
    r[0] = qdd[0] + w1 * w1 * q[0];
    r[1] = qdd[1] + w2 * w2 * q[1];
    r[2] = lambda[0];
  }
  Eigen::Vector3d unknown_scale() const { return Eigen::Vector3d(1.0, 1.0, 1.0); }
  Eigen::Vector3d residual_scale() const { return Eigen::Vector3d(1e-9, 1e-9, 1.0); }
};

NewmarkState<2, 1> oscillators_start(const Oscillators& o) {
  NewmarkState<2, 1> s;
  s.q << 1.0, 1.0;
  s.qdd << -o.w1 * o.w1, -o.w2 * o.w2;  // consistent (a = qdd at the start)
  return s;
}

NewmarkState<2, 1> integrate(const Oscillators& o, const NewmarkOptions& options, double dt,
                             long steps) {
  NewmarkState<2, 1> s = oscillators_start(o);
  for (long k = 0; k < steps; ++k) {
    const auto report = newmark_step(o, options, s, dt);
    EXPECT_TRUE(report.ok()) << describe(report.status);
    if (!report.ok()) break;
  }
  return s;
}

// Amplitude of mode i: sqrt(q^2 + (qd / w)^2) (1 for the exact solution).
double amplitude(const NewmarkState<2, 1>& s, int i, double w) {
  return std::hypot(s.q[i], s.qd[i] / w);
}

TEST(GeneralizedAlpha, ParametersFollowChungAndHulbert) {
  const NewmarkOptions trapezoidal = generalized_alpha(1.0);
  EXPECT_DOUBLE_EQ(trapezoidal.alpha_m, 0.5);
  EXPECT_DOUBLE_EQ(trapezoidal.alpha_f, 0.5);
  EXPECT_DOUBLE_EQ(trapezoidal.gamma, 0.5);
  EXPECT_DOUBLE_EQ(trapezoidal.beta, 0.25);
  const NewmarkOptions half = generalized_alpha(0.5);
  EXPECT_DOUBLE_EQ(half.alpha_m, 0.0);
  EXPECT_DOUBLE_EQ(half.alpha_f, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(half.gamma, 0.5 + 1.0 / 3.0);
  const NewmarkOptions hht = hht_alpha(0.1);
  EXPECT_DOUBLE_EQ(hht.alpha_m, 0.0);
  EXPECT_DOUBLE_EQ(hht.gamma, 0.6);
  EXPECT_DOUBLE_EQ(hht.beta, 0.3025);
  for (const NewmarkOptions& o : {trapezoidal, half, hht, generalized_alpha(0.0)})
    EXPECT_NO_THROW(validate(o));
  EXPECT_THROW(generalized_alpha(1.5), std::invalid_argument);
  EXPECT_THROW(hht_alpha(0.5), std::invalid_argument);
  NewmarkOptions bad = half;
  bad.alpha_m = 0.6;  // above alpha_f: unstable
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(GeneralizedAlpha, SecondOrderOnALinearOscillatorAgainstTheClosedForm) {
  const Oscillators o;
  const double end = 2.0;
  for (const NewmarkOptions& options : {generalized_alpha(0.9), generalized_alpha(0.5),
                                        generalized_alpha(0.0), hht_alpha(0.1), hht_alpha(0.3)}) {
    double previous = 0.0;
    for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
      const NewmarkState<2, 1> s = integrate(o, options, dt, std::lround(end / dt));
      EXPECT_NEAR(s.t, end, 1e-9);
      const double error = std::hypot(s.q[0] - std::cos(o.w1 * end), s.q[1] - std::cos(o.w2 * end));
      if (previous > 0.0) {
        EXPECT_GT(previous / error, 3.6) << "rho/alpha_f " << options.alpha_f << " dt " << dt;
        EXPECT_LT(previous / error, 4.4) << "rho/alpha_f " << options.alpha_f << " dt " << dt;
      }
      previous = error;
    }
    EXPECT_LT(previous, 1e-3);
  }
}

TEST(GeneralizedAlpha, DampsTheHighFrequencyModeAndKeepsTheLowOne) {
  Oscillators o;
  o.w1 = 1.0;
  o.w2 = 1e4;  // w2 dt = 100: unresolved
  const double dt = 0.01;
  const long steps = 50;
  const NewmarkState<2, 1> damped = integrate(o, generalized_alpha(0.5), dt, steps);
  EXPECT_LT(amplitude(damped, 1, o.w2), 1e-6);         // about 0.5^50
  EXPECT_NEAR(amplitude(damped, 0, o.w1), 1.0, 1e-4);  // w1 dt = 0.01: hardly touched
  EXPECT_NEAR(damped.q[0], std::cos(o.w1 * dt * steps), 1e-4);
  // The trapezoidal rule keeps the high mode's amplitude (spectral radius 1).
  const NewmarkState<2, 1> undamped = integrate(o, NewmarkOptions{}, dt, steps);
  EXPECT_NEAR(amplitude(undamped, 1, o.w2), 1.0, 1e-6);
  // HHT's alpha = 1/3 has rho_inf = 1/2 as well.
  EXPECT_LT(amplitude(integrate(o, hht_alpha(1.0 / 3.0), dt, steps), 1, o.w2), 1e-6);
}

TEST(GeneralizedAlpha, RhoOneIsTheTrapezoidalRule) {
  const Pendulum p;
  const NewmarkState<2, 1> trapezoidal = integrate(p, NewmarkOptions{}, 1e-3, 0.5);
  const NewmarkState<2, 1> alpha = integrate(p, generalized_alpha(1.0), 1e-3, 0.5);
  EXPECT_LT((trapezoidal.q - alpha.q).norm(), 1e-12);
  EXPECT_NEAR(trapezoidal.lambda[0], alpha.lambda[0], 1e-9 * std::abs(trapezoidal.lambda[0]));
}

TEST(GeneralizedAlpha, DampsTheStepToStepOscillationOfTheConstraintForce) {
  // Index-3 pendulum: the trapezoidal rule's tension carries an undamped period-two-steps
  // oscillation (its velocities satisfy the hidden velocity constraint only approximately; a
  // wrong start acceleration makes it large); generalized-alpha damps it out. Measure: the third
  // difference of the tension over the last 50 of 400 steps (its smooth part is ~ dt^3).
  const Pendulum p;
  const auto oscillation = [&](const NewmarkOptions& options, double start_acceleration_factor) {
    NewmarkState<2, 1> s = pendulum_start(p, 0.6);
    s.qdd *= start_acceleration_factor;
    std::vector<double> tension;
    for (int k = 0; k < 400; ++k) {
      EXPECT_TRUE(newmark_step(p, options, s, 1e-3).ok());
      tension.push_back(s.lambda[0]);
    }
    double worst = 0.0;
    for (std::size_t k = tension.size() - 50; k < tension.size(); ++k)
      worst = std::max(worst, std::abs(tension[k] - 3.0 * tension[k - 1] + 3.0 * tension[k - 2] -
                                       tension[k - 3]) /
                                  std::abs(tension[k]));
    return worst;
  };
  const NewmarkOptions trapezoidal{};
  for (const NewmarkOptions& damped : {generalized_alpha(0.8), hht_alpha(0.1)}) {
    EXPECT_GT(oscillation(trapezoidal, 1.5), 1e-3);  // wrong start: persists
    EXPECT_LT(oscillation(damped, 1.5), 1e-6);       // ... damped away
    EXPECT_GT(oscillation(trapezoidal, 1.0), 100.0 * oscillation(damped, 1.0));  // consistent
  }
}

TEST(NewmarkJacobianCache, ReusedMatrixGivesTheSameStepsWithFewerJacobians) {
  const Pendulum p;
  const NewmarkOptions o;
  NewmarkState<2, 1> fresh = pendulum_start(p, 0.6), reused = fresh;
  NewmarkJacobianCache<2, 1> cache;
  int fresh_jacobians = 0, reused_jacobians = 0;
  for (int k = 0; k < 500; ++k) {
    const auto a = newmark_step(p, o, fresh, 1e-3);
    const auto b = newmark_step(p, o, reused, 1e-3, &cache);
    ASSERT_TRUE(a.ok() && b.ok());
    fresh_jacobians += a.jacobians;
    reused_jacobians += b.jacobians;
    // Both stop at the rounding floor (kRoundingFloor), not at the same bits, and the undamped
    // period-two mode of the tension feeds such differences back: ten digits over 500 steps.
    ASSERT_LT((fresh.q - reused.q).norm(), 1e-10 * p.length) << k;
    // The tension follows q_{k+1} through the inertia, m (4 / dt^2) dq / |x|, and the trapezoidal
    // rule's undamped period-two mode keeps every rounding-level difference: 1e-6 relative.
    ASSERT_NEAR(fresh.lambda[0], reused.lambda[0], 1e-6 * std::abs(fresh.lambda[0])) << k;
  }
  EXPECT_EQ(fresh_jacobians, 500);  // one Newton iteration a step from the predictor
  EXPECT_LT(reused_jacobians, fresh_jacobians * 3 / 5);
}

}  // namespace
}  // namespace jointload::numerics
