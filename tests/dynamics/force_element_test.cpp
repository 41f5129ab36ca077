// The force-element hook of the forward engine (dynamics/force_element.hpp) and the coordinate
// drive: an element reproduces the engine's own point spring (residual and Jet Jacobian), an
// element's Jacobian matches finite differences, a Hunt-Crossley sphere run by the engine bounces
// with the analytic coefficient of restitution and keeps the energy books, and a driven
// coordinate's multiplier is the force the drive must apply.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "dynamics/equations.hpp"
#include "dynamics/force_elements.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_system.hpp"
#include "forces/contact_law.hpp"
#include "integrate.hpp"
#include "numerics/newmark.hpp"
#include "test_models.hpp"

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

constexpr int kPendulumCoordinates = 6;
using PendulumJet = ceres::Jet<double, 3 * kPendulumCoordinates>;

// Residual of the double pendulum with Jets seeded on (q, qd, qdd).
Eigen::Matrix<PendulumJet, kPendulumCoordinates, 1> jet_residual(const ForwardModel& m,
                                                                 const VectorXd& q,
                                                                 const VectorXd& qd,
                                                                 const VectorXd& qdd) {
  constexpr int n = kPendulumCoordinates;
  Eigen::Matrix<PendulumJet, n, 1> qj, qdj, qddj, r;
  for (int i = 0; i < n; ++i) {
    qj[i] = PendulumJet(q[i], i);
    qdj[i] = PendulumJet(qd[i], n + i);
    qddj[i] = PendulumJet(qdd[i], 2 * n + i);
  }
  Eigen::Matrix<PendulumJet, 0, 1> none;
  kane_residual<PendulumJet>(m, qj, qdj, qddj, none, 0.3, r);
  return r;
}

TEST(ForceElement, BundleElementReproducesThePointSpringWithItsJacobian) {
  const forces::LinearSpring law{400.0, 0.1, forces::SpringMode::kTwoWay, 3.0};
  const Vector3 anchor(0.2, 0.1, -0.1), tip(0.02, -0.18, 0.01);
  ForwardModel native = testing::double_pendulum();
  ForwardModel hooked = native;
  const BodyId link2{1};
  native.add_spring({"spring", native.add_point("anchor", kGround, anchor),
                     native.add_point("tip", link2, tip), law});
  BundleGeometry g;
  g.origin = anchor;
  g.insertion = tip;
  hooked.add_force_element(
      std::make_shared<BundleElement<2>>("spring", std::vector<BodyId>{kGround, link2}, law, g));
  const VectorXd q = testing::pendulum_q0(), qd = testing::pendulum_qd0();
  VectorXd qdd(6);
  qdd << 0.3, -1.0, 2.0, 0.5, -0.4, 1.1;
  const auto a = jet_residual(native, q, qd, qdd), b = jet_residual(hooked, q, qd, qdd);
  double scale = 0.0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(a[i].a));
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a[i].a, b[i].a, 1e-12 * scale) << "row " << i;
    for (int j = 0; j < 18; ++j) EXPECT_NEAR(a[i].v[j], b[i].v[j], 1e-9 * scale) << i << ", " << j;
  }
  // The spring does work: the element must change the residual (the comparison is not empty).
  const auto bare = jet_residual(testing::double_pendulum(), q, qd, qdd);
  EXPECT_GT(std::abs(bare[0].a - a[0].a), 1e-3 * scale);
}

// Finite-difference Jacobian of an element's loads with respect to the states (dp, dtheta, dv,
// dw), the rotation perturbed as (I + [dtheta]x) R exactly (Rodrigues, to second order).
ElementJacobian finite_difference(const ForceElement& e,
                                  const std::array<ElementBodyState, kMaxElementBodies>& s0) {
  const int nb = e.body_count();
  ElementJacobian j(6 * nb, kElementStateSize * nb);
  const double h = 1e-7;
  for (int c = 0; c < kElementStateSize * nb; ++c) {
    ElementLoads plus, minus;
    for (double sign : {1.0, -1.0}) {
      auto s = s0;
      const int body = c / kElementStateSize, part = (c % kElementStateSize) / 3, k = c % 3;
      ElementBodyState& b = s[body];
      if (part == 0) b.pose.translation[k] += sign * h;
      if (part == 1)
        b.pose.rotation =
            Eigen::AngleAxisd(sign * h, Vector3::Unit(k)).toRotationMatrix() * b.pose.rotation;
      if (part == 2) b.twist.linear[k] += sign * h;
      if (part == 3) b.twist.angular[k] += sign * h;
      e.evaluate(0.0, s, sign > 0 ? plus : minus, nullptr);
    }
    for (int i = 0; i < nb; ++i)
      for (int k = 0; k < 3; ++k) {
        j(6 * i + k, c) = (plus.force[i][k] - minus.force[i][k]) / (2 * h);
        j(6 * i + 3 + k, c) = (plus.moment[i][k] - minus.moment[i][k]) / (2 * h);
      }
  }
  return j;
}

std::array<ElementBodyState, kMaxElementBodies> some_states() {
  std::array<ElementBodyState, kMaxElementBodies> s{};
  s[0].pose.rotation = Eigen::AngleAxisd(0.3, Vector3(1, 2, 0.5).normalized()).toRotationMatrix();
  s[0].pose.translation = Vector3(0.001, 0.002, -0.001);
  s[0].twist.angular = Vector3(0.5, -0.2, 0.3);
  s[0].twist.linear = Vector3(0.02, 0.01, -0.03);
  s[1].pose.rotation = Eigen::AngleAxisd(-0.2, Vector3(0, 1, 1).normalized()).toRotationMatrix();
  s[1].pose.translation = Vector3(0.002, -0.019, 0.001);
  s[1].twist.angular = Vector3(-0.1, 0.4, 0.2);
  s[1].twist.linear = Vector3(-0.01, 0.03, 0.02);
  s[2].pose.rotation = Eigen::AngleAxisd(0.1, Vector3(1, 0, 1).normalized()).toRotationMatrix();
  s[2].pose.translation = Vector3(0.004, -0.002, 0.0);
  s[2].twist.angular = Vector3(0.2, 0.1, -0.3);
  s[2].twist.linear = Vector3(0.01, -0.02, 0.01);
  return s;
}

void expect_jacobian_matches(const ForceElement& e, int loaded_bodies) {
  const auto s = some_states();
  ElementLoads loads;
  ElementJacobian exact;
  e.evaluate(0.0, s, loads, &exact);
  ASSERT_GT(loads.magnitude_N, 0.0) << e.name() << ": the state must load the element";
  for (int i = 0; i < loaded_bodies; ++i)
    ASSERT_GT(loads.force[i].norm(), 0.0) << e.name() << ": body " << i << " carries nothing";
  const ElementJacobian fd = finite_difference(e, s);
  const double scale = fd.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((exact - fd).cwiseAbs().maxCoeff(), 1e-5 * scale) << e.name();
}

TEST(ForceElement, JacobiansMatchFiniteDifferences) {
  // A damped Blankevoort ligament wrapping over a cylinder on a third body.
  BundleGeometry wrapped;
  wrapped.origin = Vector3(0.0, 0.012, 0.0);
  wrapped.insertion = Vector3(0.0, 0.0, 0.0);
  forces::WrapCylinder cylinder;
  cylinder.point = Vector3::Zero();
  cylinder.axis = Vector3::UnitZ();
  cylinder.radius = 0.004;
  wrapped.obstacle = cylinder;
  wrapped.obstacle_slot = 2;
  const BundleElement<3> ligament("wrapped ligament", {BodyId{0}, BodyId{1}, BodyId{2}},
                                  forces::blankevoort_law(19.0e3, 0.015), wrapped);
  expect_jacobian_matches(ligament, 3);  // the obstacle is loaded: the path wraps
  // A ball pressed into a spherical cavity, Adams IMPACT.
  forces::SphereSurface ball{Vector3(0.0, -0.018, 0.0), 0.01, forces::Side::kSolid};
  forces::SphereSurface socket{Vector3(0.0, 0.0, 0.0), 0.0105, forces::Side::kCavity};
  const ContactElement contact("ball in socket", {BodyId{0}, BodyId{1}},
                               forces::make_contact_pair(ball, socket, "ball in socket"),
                               forces::rahman2013_cartilage_contact());
  expect_jacobian_matches(contact, 2);
}

// A sphere launched at a fixed plane along a prismatic joint, Hunt-Crossley contact, no gravity
// (the exact restitution relation is for a free impact).
TEST(ForceElement, HuntCrossleySphereBouncesWithTheAnalyticRestitution) {
  const double mass = 0.05, radius = 0.01, k = 2.1e7, v_in = 0.5, target = 0.7;
  const double alpha = forces::hunt_crossley_alpha_for_restitution(target, v_in);
  ForwardModel m;
  const BodyId ball = testing::add_ball_on_vertical_slide(m, mass);
  forces::SphereSurface sphere{Vector3::Zero(), radius, forces::Side::kSolid};
  forces::PlaneSurface floor{Vector3::Zero(), Vector3::UnitY()};
  m.add_force_element(
      std::make_shared<ContactElement>("ball on floor", std::vector<BodyId>{ball, kGround},
                                       forces::make_contact_pair(sphere, floor, "ball on floor"),
                                       forces::hunt_crossley_law(k, 1.5, alpha)));
  const testing::Bounce bounce = testing::drop_on_floor(m, radius, v_in);
  const double v_out = bounce.v_out, worst_books = bounce.worst_books, e0 = bounce.e0;
  ASSERT_TRUE(bounce.left) << "the ball never left the floor";
  const double e_exact = forces::hunt_crossley_restitution(alpha, v_in);
  std::printf(
      "Hunt-Crossley sphere through the engine: e = %.6f, analytic %.6f; books %.2e of E0\n",
      v_out / v_in, e_exact, worst_books / e0);
  EXPECT_NEAR(e_exact, target, 1e-9);
  EXPECT_NEAR(v_out / v_in, e_exact, 2e-4);
  EXPECT_LT(std::abs(v_out / v_in - 1.0), 0.5);  // it did lose energy
  // Books: kinetic + stored + dissipated stays the launch energy (trapezoidal sums).
  EXPECT_LT(worst_books, 1e-4 * e0);
  EXPECT_NEAR(bounce.dissipated, 0.5 * mass * (v_in * v_in - v_out * v_out), 1e-4 * e0);
}

TEST(ForceElement, DrivenCoordinateMultiplierIsTheDriveForce) {
  // A 2 kg block on a vertical slide driven y = A sin(w t) under gravity: lambda = m (y'' + g).
  const double mass = 2.0, amplitude = 0.025, omega = M_PI, g = 9.81;
  ForwardModel m;
  const BodyId block = m.add_body("block", mass, Matrix3::Identity() * 1e-3);
  Joint j;
  j.name = "ram";
  j.kind = JointKind::Prismatic;
  j.child = block;
  j.axis = Vector3::UnitY();
  m.add_joint(j);
  m.set_gravity(Vector3(0, -g, 0));
  Constraint drive;
  drive.name = "ram drive";
  drive.kind = ConstraintKind::CoordinateDrive;
  drive.coordinate = 0;
  drive.drive = [=](double t) {
    return std::array<double, 3>{amplitude * std::sin(omega * t),
                                 amplitude * omega * std::cos(omega * t),
                                 -amplitude * omega * omega * std::sin(omega * t)};
  };
  m.add_constraint(drive);
  VectorXd q0(1), qd0(1);
  q0 << 0.0;
  qd0 << amplitude * omega;
  double worst = 0.0, work = 0.0, last_power = drive_power(m, qd0, VectorXd::Constant(1, mass * g));
  double last_t = 0.0;
  const auto hook = [&](double t, const VectorXd& q, const VectorXd& qd, const VectorXd& lambda) {
    const double expected = mass * (-amplitude * omega * omega * std::sin(omega * t) + g);
    worst = std::max(worst, std::abs(lambda[0] - expected));
    EXPECT_NEAR(q[0], amplitude * std::sin(omega * t), 1e-12);
    const double power = drive_power(m, qd, lambda);
    work += 0.5 * (power + last_power) * (t - last_t);
    last_power = power;
    last_t = t;
  };
  const auto end = testing::integrate<1, 1>(m, q0, qd0, 1e-3, 1500, 0.9, hook);
  EXPECT_LT(worst, 1e-3 * mass * g);
  // Work of the drive = the change of kinetic + potential energy.
  EXPECT_NEAR(work, energy(m, end.q, end.qd).total() - energy(m, q0, qd0).total(), 1e-5);
}

TEST(ForceElement, BadElementsAreRejected) {
  ForwardModel m = testing::double_pendulum();
  BundleGeometry g;
  EXPECT_THROW(m.add_force_element(std::make_shared<BundleElement<2>>(
                   "far", std::vector<BodyId>{kGround, BodyId{5}}, forces::LinearSpring{}, g)),
               std::invalid_argument);
  EXPECT_THROW(BundleElement<2>("one body", {kGround}, forces::LinearSpring{}, g),
               std::invalid_argument);
  Constraint drive;
  drive.name = "no drive";
  drive.kind = ConstraintKind::CoordinateDrive;
  drive.coordinate = 0;
  EXPECT_THROW(m.add_constraint(drive), std::invalid_argument);
}

}  // namespace
}  // namespace jointload::dynamics
