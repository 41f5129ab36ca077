// Engin-type surface contact (point on both surfaces, normals colinear, contact coordinates solved
// with the motion): a ball on a plane against the closed form (its centre on a plane at height r),
// and a convex body in a bowl (two polynomial surfaces) for energy balance and convergence order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate.hpp"
#include "test_models.hpp"

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

const Vector3 kBallCentre(0.02, 0.04, -0.01);  // from G, body axes [m]: G low, it rocks
constexpr double kBallRadius = 0.1;

ForwardModel free_block() {
  ForwardModel m;
  const testing::LinkData a = testing::link1();
  const BodyId body = m.add_body("block", a.mass, a.inertia);
  Joint j;
  j.name = "free";
  j.kind = JointKind::Free;
  j.child = body;
  m.add_joint(j);
  m.set_gravity(Vector3(0, -9.81, 0));
  return m;
}

TEST(SurfaceContact, BallOnPlaneIsItsCentreOnAPlane) {
  ForwardModel point_model = free_block();
  Constraint centre;
  centre.name = "ball centre at height r";
  centre.point = point_model.add_point("centre", BodyId{0}, kBallCentre);
  centre.centre = Vector3(0, kBallRadius, 0);
  centre.normal = Vector3::UnitY();
  point_model.add_constraint(centre);

  ForwardModel surface_model = free_block();
  Constraint contact;
  contact.name = "ball on floor";
  contact.kind = ConstraintKind::SurfaceContact;
  contact.surface_a.body = kGround;
  contact.surface_a.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, 1.0, 1.0, "floor");
  contact.surface_b.body = BodyId{0};
  contact.surface_b.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, -1.0, 1.0, "ball");
  contact.surface_b.sphere_cap = true;  // lower cap: material above, outward normal down
  contact.surface_b.cap_centre = kBallCentre;
  contact.surface_b.cap_radius = kBallRadius;
  surface_model.add_constraint(contact);
  ASSERT_EQ(surface_model.algebraic_count(), 5);

  // Start: the ball's centre at height r, consistent velocities (the centre moves horizontally).
  const Vector3 angles(0.3, -0.2, 0.5);
  const Matrix3 r = kane::rotation_matrix(kane::RotationSequence::BodyXYZ, angles);
  const Vector3 g = Vector3(0.1, kBallRadius, -0.05) - r * kBallCentre;
  const Vector3 w(0.3, -0.4, 0.2);  // slow enough for the contact to stay on the lower cap
  Vector3 v(0.4, 0.3, -0.2);
  v.y() -= (v + w.cross(r * kBallCentre)).y();
  Matrix3 e;
  for (int i = 0; i < 3; ++i)
    e.col(i) =
        kane::angular_velocity<double>(kane::RotationSequence::BodyXYZ, angles, Vector3::Unit(i));
  VectorXd q0(6), qd0(6);
  q0 << g, angles;
  qd0 << v, e.inverse() * w;
  VectorXd qdd0, lambda0;
  accelerations(point_model, q0, qd0, 0.0, qdd0, lambda0);

  const double dt = 1e-3;
  const int steps = 400;
  const auto point_run = testing::integrate<6, 1>(point_model, q0, qd0, dt, steps);

  ForwardSystem<6, 5> system(surface_model);
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 10.0;
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-12;
  numerics::NewmarkState<6, 5> s;
  s.q = q0;
  s.qd = qd0;
  s.qdd = qdd0;
  const Vector3 touch = g + r * kBallCentre - Vector3(0, kBallRadius, 0);
  const Vector3 touch_body = r.transpose() * (touch - g);
  s.lambda << lambda0[0], touch.x(), touch.z(), touch_body.x(), touch_body.z();
  double worst_row = 0.0;
  for (int k = 0; k < steps; ++k) {
    const auto report = numerics::newmark_step(system, options, s, dt);
    ASSERT_TRUE(report.ok()) << "t = " << report.failed_at << ": "
                             << numerics::describe(report.status);
    Eigen::Matrix<double, 11, 1> rows;
    system.residual(s.q, s.qd, s.qdd, s.lambda, s.t, rows);
    worst_row = std::max(worst_row, rows.tail<5>().cwiseAbs().maxCoeff());
  }
  {  // the general consistent start reproduces the point model's index-1 start
    VectorXd qdd_start, x_start(5);
    x_start << 0.0, touch.x(), touch.z(), touch_body.x(), touch_body.z();
    consistent_start(surface_model, q0, qd0, 0.0, qdd_start, x_start);
    std::printf("consistent_start vs point model: |dqdd| %.3e of %.3e, |d lambda| %.3e of %.3e\n",
                (qdd_start - qdd0).cwiseAbs().maxCoeff(), qdd0.cwiseAbs().maxCoeff(),
                std::abs(x_start[0] - lambda0[0]), std::abs(lambda0[0]));
    EXPECT_LT((qdd_start - qdd0).cwiseAbs().maxCoeff(), 1e-8 * qdd0.cwiseAbs().maxCoeff());
    EXPECT_LT(std::abs(x_start[0] - lambda0[0]), 1e-8 * std::abs(lambda0[0]));
  }
  const double q_difference = (s.q - point_run.q).cwiseAbs().maxCoeff();
  const double lambda_difference = std::abs(s.lambda[0] - point_run.lambda[0]);
  std::printf(
      "ball on plane vs centre on plane, 0.4 s: |dq| %.3e, |d lambda| %.3e N (lambda %.4f),"
      " worst contact row %.3e\n",
      q_difference, lambda_difference, s.lambda[0], worst_row);
  EXPECT_LT(q_difference, 1e-10);
  // Index 3: a multiplier answers a position difference eps with about 4 m eps / dt^2
  // (numerics/newmark.hpp), so the two formulations' rounding differences in q bound this.
  EXPECT_LT(lambda_difference,
            4.0 * testing::link1().mass * std::max(q_difference, 1e-15) / (dt * dt));
  EXPECT_LT(worst_row, 1e-13);  // m: rounding of 0.1 m positions
}

// A convex body (y' = -0.1 + 2 x'^2 + 3 z'^2 + x' z', material above) in a bowl
// (y = 1.5 x^2 + 1 z^2 - 0.5 x z, material below), starting at rest in equilibrium, pushed by a
// smooth force and torque pulse: energy balance and second order.
struct BowlRun {
  VectorXd q;
  double energy_error = 0.0, energy_scale = 0.0, worst_row = 0.0, min_lambda = 1e300;
};

BowlRun run_bowl(double dt, double rho_inf) {
  ForwardModel model = free_block();
  const double pulse = 0.2;
  const auto shape = [pulse](double t) {
    return t < pulse ? std::pow(std::sin(M_PI * t / pulse), 2) : 0.0;
  };
  KnownLoad push;
  push.name = "push";
  push.point = model.mass_centre(BodyId{0});
  push.value = [shape](double t) -> Vector3 { return Vector3(3.0, 0.0, -1.5) * shape(t); };
  model.add_known_load(push);
  KnownLoad twist;
  twist.name = "twist";
  twist.is_torque = true;
  twist.body = BodyId{0};
  twist.value = [shape](double t) -> Vector3 { return Vector3(0.05, 0.3, 0.1) * shape(t); };
  model.add_known_load(twist);
  Constraint contact;
  contact.name = "body in bowl";
  contact.kind = ConstraintKind::SurfaceContact;
  // Coefficients a00, a01, a02, a10, a11, a20 (p major): y = a00 + a01 z + a02 z^2 + ...
  contact.surface_a.polynomial =
      forces::polynomial_surface({0.0, 0.0, 1.0, 0.0, -0.5, 1.5}, 1, 0, 2, 1.0, 1.0, "bowl");
  contact.surface_b.body = BodyId{0};
  contact.surface_b.polynomial =
      forces::polynomial_surface({-0.1, 0.0, 3.0, 0.0, 1.0, 2.0}, 1, 0, 2, -1.0, 1.0, "body");
  model.add_constraint(contact);
  ForwardSystem<6, 5> system(model);
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 10.0;
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-12;
  if (rho_inf >= 0) options = numerics::generalized_alpha(rho_inf, options);
  numerics::NewmarkState<6, 5> s;       // rho_inf < 0: the trapezoidal rule
  s.q << 0.0, 0.1, 0.0, 0.0, 0.0, 0.0;  // G 0.1 above the bowl's bottom, contact at (0,0)
  s.lambda << testing::link1().mass * 9.81, 0.0, 0.0, 0.0, 0.0;
  const double e0 = energy(model, s.q, s.qd).total();
  BowlRun out;
  double work = 0.0;
  const auto power = [&](double t, const VectorXd& qd, const VectorXd& q) {
    const Matrix3 r =
        kane::rotation_matrix(kane::RotationSequence::BodyXYZ, Vector3(q.segment<3>(3)));
    Matrix3 e;
    for (int i = 0; i < 3; ++i)
      e.col(i) = kane::angular_velocity<double>(kane::RotationSequence::BodyXYZ,
                                                Vector3(q.segment<3>(3)), Vector3::Unit(i));
    (void)r;
    return push.value(t).dot(qd.head<3>()) + twist.value(t).dot(e * qd.segment<3>(3));
  };
  VectorXd q_prev = s.q, qd_prev = s.qd;
  double t_prev = 0.0;
  const int steps = static_cast<int>(0.4 / dt + 0.5);
  for (int k = 0; k < steps; ++k) {
    const auto report = numerics::newmark_step(system, options, s, dt);
    if (!report.ok()) {
      ADD_FAILURE() << "t = " << report.failed_at << ": " << numerics::describe(report.status);
      break;
    }
    work += 0.5 * dt * (power(t_prev, qd_prev, q_prev) + power(s.t, s.qd, s.q));
    q_prev = s.q;
    qd_prev = s.qd;
    t_prev = s.t;
    const Energy e = energy(model, s.q, s.qd);
    out.energy_scale = std::max(out.energy_scale, e.kinetic);
    out.energy_error = std::max(out.energy_error, std::abs(e.total() - e0 - work));
    Eigen::Matrix<double, 11, 1> rows;
    system.residual(s.q, s.qd, s.qdd, s.lambda, s.t, rows);
    out.worst_row = std::max(out.worst_row, rows.tail<5>().cwiseAbs().maxCoeff());
    out.min_lambda = std::min(out.min_lambda, s.lambda[0]);
  }
  out.q = s.q;
  return out;
}

// Order from successive halvings: |q_dt - q_dt/2| / |q_dt/2 - q_dt/4| -> 2^p = 4.
TEST(SurfaceContact, BodyInABowlBalancesEnergyAndIsSecondOrder) {
  double previous = 0.0;
  VectorXd q_previous;
  for (int halving = 0; halving < 4; ++halving) {
    const double dt = 1e-3 / (1 << halving);
    const BowlRun run = run_bowl(dt, -1.0);
    const double error = halving ? (run.q - q_previous).norm() : 0.0;
    q_previous = run.q;
    std::printf(
        "bowl, trapezoidal dt %.2e: |E - E0 - W| / max T = %.3e, worst contact row %.2e,"
        " min lambda %.3f N, |q - q_dt*2| %.3e",
        dt, run.energy_error / run.energy_scale, run.worst_row, run.min_lambda, error);
    if (halving > 1) std::printf(", ratio %.2f", previous / error);
    std::printf("\n");
    EXPECT_LT(run.energy_error / run.energy_scale, 1e-3);
    EXPECT_LT(run.worst_row, 1e-13);
    if (halving > 1) {
      EXPECT_GT(previous / error, 3.5);
      EXPECT_LT(previous / error, 4.6);
    }
    previous = error;
  }
  const BowlRun damped = run_bowl(1.25e-4, 0.8);
  std::printf("bowl, generalized-alpha 0.8 dt 1.25e-4: |q - q_trapezoidal| %.3e, energy %.3e\n",
              (damped.q - q_previous).norm(), damped.energy_error / damped.energy_scale);
  EXPECT_LT((damped.q - q_previous).norm(), 1e-4);
}

}  // namespace
}  // namespace jointload::dynamics

namespace jointload::dynamics {
namespace {

// A failing step reports why, when and from where: a ball whose centre is 0.15 m below G topples,
// its contact point runs past the equator of the body's lower cap (the cap is a height field,
// defined only there) and Newton meets a non-finite residual. The state stays at the last
// converged step.
TEST(SurfaceContact, AFailedStepReportsTimeAndState) {
  ForwardModel model = free_block();
  Constraint contact;
  contact.name = "ball on floor";
  contact.kind = ConstraintKind::SurfaceContact;
  contact.surface_a.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, 1.0, 1.0, "floor");
  contact.surface_b.body = BodyId{0};
  contact.surface_b.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, -1.0, 1.0, "ball");
  contact.surface_b.sphere_cap = true;
  const Vector3 centre(0.02, -0.15, -0.01);
  contact.surface_b.cap_centre = centre;
  contact.surface_b.cap_radius = kBallRadius;
  model.add_constraint(contact);
  ForwardSystem<6, 5> system(model);
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 10.0;
  numerics::NewmarkOptions options;
  options.max_halvings = 3;
  numerics::NewmarkState<6, 5> s;
  const Vector3 angles(0.3, -0.2, 0.5);
  const Matrix3 r = kane::rotation_matrix(kane::RotationSequence::BodyXYZ, angles);
  const Vector3 g = Vector3(0.1, kBallRadius, -0.05) - r * centre;
  const Vector3 touch_body = r.transpose() * (Vector3(0.1, 0.0, -0.05) - g);
  s.q << g, angles;
  s.lambda << 10.0, 0.1, -0.05, touch_body.x(), touch_body.z();
  numerics::NewmarkStepReport<6, 5> report;
  for (int k = 0; k < 2000 && report.ok(); ++k) {
    const numerics::NewmarkState<6, 5> before = s;
    report = numerics::newmark_step(system, options, s, 1e-3);
    if (!report.ok()) {
      EXPECT_EQ(s.t, before.t);  // unchanged
      EXPECT_EQ(s.q, before.q);
    }
  }
  ASSERT_FALSE(report.ok()) << "the ball was expected to topple off its cap";
  std::printf("toppling ball: %s at t = %.6f s, last converged t = %.6f s, halvings %d\n",
              numerics::describe(report.status), report.failed_at, report.last_converged.t,
              report.halvings);
  EXPECT_GT(report.failed_at, report.last_converged.t);
  EXPECT_GE(report.last_converged.t, s.t);
  EXPECT_EQ(report.halvings, options.max_halvings);
}

}  // namespace
}  // namespace jointload::dynamics
