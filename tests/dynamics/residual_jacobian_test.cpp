// ForwardSystem::residual_jacobian (the body-only part in Jet<n>, the rest in Jet<n + m>) against
// the plain Jet<n + m> pass of the residual and against central differences of the double
// residual, on a tree of two bodies with every kind of load: a surface contact (sphere cap on a
// floor), a taut ligament, a known follower torque, a coordinate spring and gravity.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>

#include "dynamics/forward_system.hpp"
#include "test_models.hpp"

namespace jointload::dynamics {
namespace {

constexpr int kN = 6, kM = 5;

ForwardModel loaded_pendulum() {
  ForwardModel m = testing::double_pendulum();
  Constraint contact;
  contact.name = "cap on floor";
  contact.kind = ConstraintKind::SurfaceContact;
  contact.surface_a.body = kGround;
  contact.surface_a.polynomial = forces::polynomial_surface({-0.6}, 1, 0, 2, 1.0, 1.0, "floor");
  contact.surface_b.body = BodyId{1};
  contact.surface_b.polynomial = forces::polynomial_surface({0.0}, 1, 0, 2, -1.0, 1.0, "cap");
  contact.surface_b.sphere_cap = true;
  contact.surface_b.cap_centre = Vector3(0.01, -0.1, 0.02);
  contact.surface_b.cap_radius = 0.05;
  m.add_constraint(contact);
  const PointId from = m.add_point("ground site", kGround, Vector3(0.1, 0.05, -0.05));
  const PointId to = m.add_point("link1 site", BodyId{0}, Vector3(0.02, -0.1, 0.03));
  m.add_ligament({"bundle", from, to, forces::engin_law(2e5, 1e-3, 3.0)});  // always taut
  KnownLoad torque;
  torque.name = "follower torque";
  torque.is_torque = true;
  torque.in_body_axes = true;
  torque.body = BodyId{1};
  torque.value = [](double t) { return Vector3(0.3, -0.2 * t, 0.1); };
  m.add_known_load(torque);
  m.add_coordinate_spring({"hinge spring", 4, 2.0, 0.1, 0.05});
  return m;
}

TEST(ResidualJacobian, MixedJetsGiveTheFullJetJacobian) {
  const ForwardModel model = loaded_pendulum();
  ASSERT_EQ(model.algebraic_count(), kM);
  const ForwardSystem<kN, kM> system(model);
  Eigen::Matrix<double, kN, 1> q, qd, qdd;
  q << 0.3, -0.2, 0.1, 0.4, 0.2, -0.3;
  qd << 0.5, 0.1, -0.4, 0.2, -0.6, 0.3;
  qdd << -1.0, 2.0, 0.5, -0.7, 1.5, 0.2;
  Eigen::Matrix<double, kM, 1> lambda;
  lambda << 12.0, 0.05, -0.02, 0.012, 0.025;  // force, floor (u, v), cap (u, v)
  const double dt = 1e-3, c_v = 2.0 / dt, c_a = 4.0 / (dt * dt), t = 0.2;

  Eigen::Matrix<double, kN + kM, 1> r;
  Eigen::Matrix<double, kN + kM, kN + kM> jacobian;
  system.residual_jacobian(q, qd, qdd, lambda, c_v, c_a, t, r, jacobian);

  // The plain pass: one Jet<n + m> seeded as numerics/newmark.hpp seeds it.
  using Jet = ceres::Jet<double, kN + kM>;
  Eigen::Matrix<Jet, kN, 1> qj, qdj, qddj;
  for (int i = 0; i < kN; ++i) {
    qj[i] = Jet(q[i], i);
    qdj[i] = Jet(qd[i]);
    qdj[i].v[i] = c_v;
    qddj[i] = Jet(qdd[i]);
    qddj[i].v[i] = c_a;
  }
  Eigen::Matrix<Jet, kM, 1> lj;
  for (int i = 0; i < kM; ++i) lj[i] = Jet(lambda[i], kN + i);
  Eigen::Matrix<Jet, kN + kM, 1> rj;
  system.residual(qj, qdj, qddj, lj, t, rj);

  Eigen::Matrix<double, kN + kM, 1> r_double;
  system.residual(q, qd, qdd, lambda, t, r_double);

  double worst_value = 0.0, worst_jet = 0.0, worst_difference = 0.0;
  for (int i = 0; i < kN + kM; ++i) {
    const double row_scale = std::max(1.0, rj[i].v.cwiseAbs().maxCoeff());
    worst_value = std::max(worst_value, std::abs(r[i] - rj[i].a) / std::max(1.0, std::abs(r[i])));
    worst_value =
        std::max(worst_value, std::abs(r[i] - r_double[i]) / std::max(1.0, std::abs(r[i])));
    worst_jet = std::max(worst_jet,
                         (jacobian.row(i) - rj[i].v.transpose()).cwiseAbs().maxCoeff() / row_scale);
  }
  // Central differences of the double residual along each unknown (q_j moves qd_j and qdd_j by
  // c_v and c_a times its step, as in a Newmark step).
  for (int j = 0; j < kN + kM; ++j) {
    const double h = 1e-6;
    Eigen::Matrix<double, kN, 1> qp = q, qm = q, qdp = qd, qdm = qd, qddp = qdd, qddm = qdd;
    Eigen::Matrix<double, kM, 1> lp = lambda, lm = lambda;
    if (j < kN) {
      qp[j] += h;
      qm[j] -= h;
      qdp[j] += c_v * h;
      qdm[j] -= c_v * h;
      qddp[j] += c_a * h;
      qddm[j] -= c_a * h;
    } else {
      lp[j - kN] += h;
      lm[j - kN] -= h;
    }
    Eigen::Matrix<double, kN + kM, 1> rp, rm;
    system.residual(qp, qdp, qddp, lp, t, rp);
    system.residual(qm, qdm, qddm, lm, t, rm);
    for (int i = 0; i < kN + kM; ++i) {
      const double row_scale = std::max(1.0, jacobian.row(i).cwiseAbs().maxCoeff());
      worst_difference = std::max(worst_difference,
                                  std::abs((rp[i] - rm[i]) / (2 * h) - jacobian(i, j)) / row_scale);
    }
  }
  std::printf("mixed vs full Jet: values %.2e, Jacobian %.2e; vs central differences %.2e\n",
              worst_value, worst_jet, worst_difference);
  EXPECT_LT(worst_value, 1e-13);
  EXPECT_LT(worst_jet, 1e-13);
  EXPECT_LT(worst_difference, 1e-6);
  // The contact columns are really there (a contact force and its point move the residual).
  EXPECT_GT(jacobian.col(kN).head<kN>().cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT(jacobian.col(kN + 3).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace jointload::dynamics
