// Kane's forward equations of dynamics::ForwardModel checked against Lagrange's equations by
// finite differences, energy conservation, constraint satisfaction and convergence order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate.hpp"
#include "test_models.hpp"

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

TEST(ForwardDynamics, MassMatrixIsSymmetricAndGivesTheKineticEnergy) {
  const ForwardModel model = testing::double_pendulum();
  const VectorXd q = testing::pendulum_q0(), qd = testing::pendulum_qd0();
  const Eigen::MatrixXd m = mass_matrix(model, q);
  EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
  EXPECT_NEAR(0.5 * qd.dot(m * qd), energy(model, q, qd).kinetic, 1e-14);
}

// Lagrange: f = -Mdot qd + d/dq (qd^T M qd / 2) - dV/dq, all by central differences.
TEST(ForwardDynamics, ForcingAgreesWithLagrangesEquations) {
  const ForwardModel model = testing::double_pendulum();
  const VectorXd q = testing::pendulum_q0(), qd = testing::pendulum_qd0();
  const int n = 6;
  const double h = 1e-5;
  Eigen::MatrixXd m_dot = Eigen::MatrixXd::Zero(n, n);
  VectorXd lagrange(n);
  for (int i = 0; i < n; ++i) {
    const VectorXd dq = h * VectorXd::Unit(n, i);
    m_dot += qd[i] * (mass_matrix(model, q + dq) - mass_matrix(model, q - dq)) / (2 * h);
    const Energy plus = energy(model, q + dq, qd), minus = energy(model, q - dq, qd);
    lagrange[i] = (plus.kinetic - minus.kinetic - plus.gravity + minus.gravity) / (2 * h);
  }
  lagrange -= m_dot * qd;
  const VectorXd f = forcing(model, q, qd, 0.0);
  std::printf("forcing vs Lagrange: |diff| %.3e of |f| %.3e\n", (f - lagrange).norm(), f.norm());
  EXPECT_LT((f - lagrange).norm(), 1e-8 * f.norm());
}

TEST(ForwardDynamics, ConstraintJacobianIsTheDerivativeOfPhi) {
  const ForwardModel model = testing::sliding_body(true);
  VectorXd q, qd;
  testing::sliding_start(true, q, qd);
  EXPECT_LT(std::abs(constraint_values(model, q)[0]), 1e-15);
  const Eigen::MatrixXd g = constraint_jacobian(model, q);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    const VectorXd dq = h * VectorXd::Unit(6, i);
    const double fd =
        (constraint_values(model, q + dq)[0] - constraint_values(model, q - dq)[0]) / (2 * h);
    EXPECT_NEAR(g(0, i), fd, 1e-9) << "coordinate " << i;
  }
  EXPECT_LT(std::abs(g.row(0).dot(qd)), 1e-15);  // the start is consistent
}

double max_energy_drift(const ForwardModel& model, const VectorXd& q0, const VectorXd& qd0,
                        double dt, int steps, bool constrained) {
  const double e0 = energy(model, q0, qd0).total();
  double drift = 0.0, scale = energy(model, q0, qd0).kinetic;  // relative to the largest T
  const testing::StepHook hook = [&](double, const VectorXd& q, const VectorXd& qd,
                                     const VectorXd&) {
    const Energy e = energy(model, q, qd);
    scale = std::max(scale, e.kinetic);
    drift = std::max(drift, std::abs(e.total() - e0));
  };
  if (constrained)
    testing::integrate<6, 1>(model, q0, qd0, dt, steps, -1.0, hook);
  else
    testing::integrate<6, 0>(model, q0, qd0, dt, steps, -1.0, hook);
  return drift / scale;
}

TEST(ForwardDynamics, DoublePendulumConservesEnergy) {
  const ForwardModel model = testing::double_pendulum();
  const double drift =
      max_energy_drift(model, testing::pendulum_q0(), testing::pendulum_qd0(), 1e-3, 2000, false);
  std::printf("double pendulum, Newmark dt 1e-3, 2 s: max |E - E0| / max T = %.3e\n", drift);
  EXPECT_LT(drift, 1e-4);
}

TEST(ForwardDynamics, SlidingContactIsWorklessAndHeld) {
  for (bool sphere : {false, true}) {
    const ForwardModel model = testing::sliding_body(sphere);
    VectorXd q0, qd0;
    testing::sliding_start(sphere, q0, qd0);
    // 0.5 s: later the middle Euler angle nears -90 deg (gimbal lock of the free joint's angles).
    const double drift = max_energy_drift(model, q0, qd0, 5e-4, 1000, true);
    double worst_phi = 0.0;
    const testing::StepHook hook = [&](double, const VectorXd& q, const VectorXd&,
                                       const VectorXd&) {
      worst_phi = std::max(worst_phi, std::abs(constraint_values(model, q)[0]));
    };
    testing::integrate<6, 1>(model, q0, qd0, 5e-4, 1000, -1.0, hook);
    std::printf("%s, Newmark dt 5e-4, 0.5 s: max |E - E0| / max T = %.3e, max |Phi| = %.3e m\n",
                sphere ? "point on sphere" : "point on plane", drift, worst_phi);
    EXPECT_LT(drift, 1e-4);
    EXPECT_LT(worst_phi, 1e-13);
  }
}

// Global error at t = 0.5 s against a dt/16 run: the ratio for halved dt must be near 4.
template <int M>
void expect_second_order(const ForwardModel& model, const VectorXd& q0, const VectorXd& qd0,
                         double rho_inf, const char* what) {
  const double t_end = 0.5, dt = 1e-2;
  const auto reference = testing::integrate<6, M>(model, q0, qd0, dt / 16,
                                                  static_cast<int>(16 * t_end / dt + 0.5), rho_inf);
  double previous = 0.0;
  for (int halving = 0; halving < 3; ++halving) {
    const int factor = 1 << halving;
    const auto run = testing::integrate<6, M>(model, q0, qd0, dt / factor,
                                              static_cast<int>(factor * t_end / dt + 0.5), rho_inf);
    const double error = (run.q - reference.q).norm();
    std::printf("%s dt %.5f: |q - q_ref| = %.3e%s", what, dt / factor, error, halving ? "" : "\n");
    if (halving) {
      std::printf("  ratio %.2f\n", previous / error);
      EXPECT_GT(previous / error, 3.5);
      EXPECT_LT(previous / error, 4.6);
    }
    previous = error;
  }
}

TEST(ForwardDynamics, NewmarkIsSecondOrder) {
  expect_second_order<0>(testing::double_pendulum(), testing::pendulum_q0(),
                         testing::pendulum_qd0(), -1.0, "pendulum Newmark");
  VectorXd q0, qd0;
  testing::sliding_start(false, q0, qd0);
  expect_second_order<1>(testing::sliding_body(false), q0, qd0, -1.0, "slider Newmark");
}

TEST(ForwardDynamics, GeneralizedAlphaIsSecondOrder) {
  expect_second_order<0>(testing::double_pendulum(), testing::pendulum_q0(),
                         testing::pendulum_qd0(), 0.8, "pendulum gen-alpha 0.8");
  VectorXd q0, qd0;
  testing::sliding_start(true, q0, qd0);
  expect_second_order<1>(testing::sliding_body(true), q0, qd0, 0.8, "sphere slider gen-alpha 0.8");
}

TEST(ForwardDynamics, ModelMistakesAreRejected) {
  ForwardModel m;
  EXPECT_THROW(m.add_body("massless", 0.0, Matrix3::Identity()), std::invalid_argument);
  const BodyId b = m.add_body("b", 1.0, Matrix3::Identity());
  Joint j;
  j.child = b;
  j.axis = Vector3::Zero();
  EXPECT_THROW(m.add_joint(j), std::invalid_argument);
  EXPECT_THROW(m.check_complete(), std::invalid_argument);
  EXPECT_THROW((ForwardSystem<1, 0>(m)), std::invalid_argument);
}

}  // namespace
}  // namespace jointload::dynamics

namespace jointload::dynamics {
namespace {

// The step-to-step oscillation of an index-3 multiplier: the trapezoidal rule leaves the
// period-2-steps mode of lambda undamped, so every local error (an inconsistent start, the
// truncation error of each step) feeds it; generalized-alpha (rho_inf = 0.8) damps it. Measured
// by the second difference |lambda_k - 2 lambda_k-1 + lambda_k-2| / 4 over steps 190-200
// (the smooth motion contributes lambda'' dt^2 / 4).
double lambda_oscillation(double rho_inf, bool consistent) {
  const ForwardModel model = testing::sliding_body(false);
  VectorXd q0, qd0, qdd0, lambda0;
  testing::sliding_start(false, q0, qd0);
  accelerations(model, q0, qd0, 0.0, qdd0, lambda0);
  ForwardSystem<6, 1> system(model);
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 10.0;
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-12;
  options = numerics::generalized_alpha(rho_inf, options);
  numerics::NewmarkState<6, 1> s;
  s.q = q0;
  s.qd = qd0;
  if (consistent) {
    s.qdd = qdd0;
    s.a = qdd0;
    s.lambda = lambda0;
  }
  const double dt = 1e-3;
  double l1 = 0.0, l2 = 0.0, worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const auto report = numerics::newmark_step(system, options, s, dt);
    if (!report.ok()) {
      ADD_FAILURE() << "t = " << report.failed_at;
      break;
    }
    if (k >= 190) worst = std::max(worst, std::abs(s.lambda[0] - 2 * l1 + l2) / 4);
    l2 = l1;
    l1 = s.lambda[0];
  }
  return worst;
}

TEST(ForwardDynamics, GeneralizedAlphaDampsTheMultiplierOscillation) {
  for (bool consistent : {true, false}) {
    const double trapezoidal = lambda_oscillation(1.0, consistent);
    const double damped = lambda_oscillation(0.8, consistent);
    std::printf(
        "lambda step-to-step oscillation at 0.2 s, dt 1e-3, %s start [N]: trapezoidal "
        "%.3e, generalized-alpha 0.8 %.3e\n",
        consistent ? "consistent" : "inconsistent (qdd = 0, lambda = 0)", trapezoidal, damped);
    EXPECT_LT(damped, 0.01 * trapezoidal);
  }
}

}  // namespace
}  // namespace jointload::dynamics
