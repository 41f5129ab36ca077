// The engine additions for Engin's 3-D knee (dynamics/forward_model.hpp): ligament bundles
// (PointLigament), loads in body axes (KnownLoad::in_body_axes) and released surface contacts
// (Constraint::released: the multiplier unknown becomes the gap).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "integrate.hpp"
#include "test_models.hpp"

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

ForwardModel free_body() {
  ForwardModel m;
  const testing::LinkData a = testing::link1();
  const BodyId body = m.add_body("body", a.mass, a.inertia);
  Joint j;
  j.name = "free";
  j.kind = JointKind::Free;
  j.child = body;
  m.add_joint(j);
  return m;
}

// A free body hung by an Engin-law and an Outten-law bundle (tension only) swings: the generalized
// force is -dV/dq of the bundles' strain energy (central differences), and Newmark keeps
// kinetic + strain energy up to its second-order error (3.1e-5 at dt = 1e-4 s, 4x less at dt/2).
TEST(EngineAdditions, LigamentForceIsMinusTheGradientOfItsEnergyAndEnergyIsKept) {
  ForwardModel m = free_body();
  const PointId a1 = m.add_point("a1", kGround, Vector3(0.1, 0.3, 0.0));
  const PointId a2 = m.add_point("a2", kGround, Vector3(-0.1, 0.3, 0.05));
  const PointId b1 = m.add_point("b1", BodyId{0}, Vector3(0.05, 0.1, 0.02));
  const PointId b2 = m.add_point("b2", BodyId{0}, Vector3(-0.04, 0.1, -0.03));
  m.add_ligament({"one", a1, b1, forces::engin_law(2e5, 0.15)});
  m.add_ligament({"two", a2, b2, forces::outten_law(3000.0, 0.16)});
  VectorXd q(6), qd = VectorXd::Zero(6);
  q << 0.01, 0.02, -0.01, 0.1, -0.2, 0.3;
  const VectorXd f = forcing(m, q, qd, 0.0);
  for (int r = 0; r < 6; ++r) {
    const double h = 1e-6;
    VectorXd plus = q, minus = q;
    plus[r] += h;
    minus[r] -= h;
    const double gradient = (energy(m, plus, qd).elastic - energy(m, minus, qd).elastic) / (2 * h);
    EXPECT_NEAR(f[r], -gradient, 1e-6 * (1.0 + std::abs(gradient))) << "coordinate " << r;
  }
  ASSERT_GT(energy(m, q, qd).elastic, 0.0);  // both bundles taut: the check is not vacuous
  const double e0 = energy(m, q, qd).total();
  std::vector<double> errors;
  for (const double dt : {1e-4, 5e-5}) {
    double worst = 0.0;
    testing::integrate<6, 0>(m, q, qd, dt, static_cast<int>(std::lround(0.2 / dt)), -1.0,
                             [&](double, const VectorXd& qs, const VectorXd& qds, const VectorXd&) {
                               worst = std::max(worst, std::abs(energy(m, qs, qds).total() - e0));
                             });
    std::printf("bundles: dt %g, max |E - E0| / E0 = %.3g\n", dt, worst / e0);
    errors.push_back(worst / e0);
  }
  EXPECT_LT(errors[0], 1e-4);
  EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.4);  // the trapezoidal rule's error, second order
}

// A torque constant in body axes: its generalized force is w_r . (R tau) (a follower), not
// w_r . tau.
TEST(EngineAdditions, BodyAxesTorqueTurnsWithTheBody) {
  ForwardModel m = free_body();
  const Vector3 tau(0.3, -0.2, 0.5);
  KnownLoad torque;
  torque.name = "follower";
  torque.is_torque = true;
  torque.in_body_axes = true;
  torque.body = BodyId{0};
  torque.value = [tau](double) { return tau; };
  m.add_known_load(torque);
  VectorXd q(6), qd = VectorXd::Zero(6);
  q << 0.0, 0.0, 0.0, 0.4, -0.3, 0.7;
  const VectorXd f = forcing(m, q, qd, 0.0);
  const Matrix3 r = kane::rotation_matrix(kane::RotationSequence::BodyXYZ, Vector3(q.tail<3>()));
  for (int i = 0; i < 3; ++i) {
    const Vector3 w = kane::angular_velocity<double>(kane::RotationSequence::BodyXYZ,
                                                     Vector3(q.tail<3>()), Vector3::Unit(i));
    EXPECT_NEAR(f[3 + i], w.dot(r * tau), 1e-12);
    EXPECT_GT(std::abs(w.dot(r * tau) - w.dot(tau)), 1e-3);  // a fixed torque would differ
  }
}

// A ball above a floor with the contact released: the gap unknown solves to the ball's height
// above the floor (centre height - r) and the contact carries no force (the body falls freely).
TEST(EngineAdditions, ReleasedContactSolvesTheGap) {
  const Vector3 centre(0.02, 0.04, -0.01);
  const double radius = 0.1;
  ForwardModel m = free_body();
  m.set_gravity(Vector3(0, -9.81, 0));
  Constraint contact;
  contact.name = "ball on floor";
  contact.kind = ConstraintKind::SurfaceContact;
  contact.surface_a.body = kGround;
  contact.surface_a.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, 1.0, 1.0, "floor");
  contact.surface_b.body = BodyId{0};
  contact.surface_b.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, -1.0, 1.0, "ball");
  contact.surface_b.sphere_cap = true;
  contact.surface_b.cap_centre = centre;
  contact.surface_b.cap_radius = radius;
  m.add_constraint(contact);
  m.set_released(0, true);
  EXPECT_FALSE(m.is_multiplier(0));
  const Vector3 angles(0.3, -0.2, 0.5);
  const Matrix3 r = kane::rotation_matrix(kane::RotationSequence::BodyXYZ, angles);
  const double height = 0.013;  // of the ball's lowest point above the floor
  const Vector3 g = Vector3(0.1, radius + height, -0.05) - r * centre;
  VectorXd q(6), qdd(6), x(5);
  q << g, angles;
  x << 0.0, 0.1, -0.05, 0.1, -0.05;  // gap guess 0, contact-to-be under the centre
  ForwardSystem<6, 5> system(m);
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-12;
  numerics::NewmarkState<6, 5> s;
  s.q = q;
  s.qdd[1] = -9.81;  // free fall
  s.lambda = x;      // Newton solves the gap and the contact-to-be with the first step
  const double dt = 1e-3;
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(numerics::newmark_step(system, options, s, dt).ok());
  const double t = 20 * dt;
  EXPECT_NEAR(s.lambda[0], height - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(s.qdd[1], -9.81, 1e-9);  // no contact force while released
  // consistent_start treats the gap as a length (not a multiplier): free fall again.
  VectorXd q1 = s.q, qd1 = s.qd, x1 = s.lambda;
  consistent_start(m, q1, qd1, t, qdd, x1);
  EXPECT_NEAR(qdd[1], -9.81, 1e-8);
  EXPECT_NEAR(x1[0], s.lambda[0], 1e-15);
}

}  // namespace
}  // namespace jointload::dynamics
