// Mesh contact as a force element (dynamics/mesh_contact_element.hpp): an icosphere ball in a
// spherical socket against the analytic ball (depth within the bound its tessellation allows,
// normal, force), its depth derivative against finite differences, and an icosphere dropped on a
// plane through the engine with the analytic Hunt-Crossley restitution and closed energy books.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "common/error.hpp"
#include "dynamics/force_elements.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/mesh_contact_element.hpp"
#include "forces/contact_law.hpp"
#include "forces/triangle_mesh.hpp"
#include "integrate.hpp"

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

// Largest angle between the two ends of an edge of a mesh centred at the origin.
double largest_edge_angle(const forces::TriangleMesh& mesh) {
  double worst = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vector3 a = mesh.vertices[t[k]], b = mesh.vertices[t[(k + 1) % 3]];
      worst = std::max(worst, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
    }
  return worst;
}

TEST(MeshContactElement, IcosphereInASocketMatchesTheAnalyticBall) {
  // Ball r = 10 mm (body 0) in a 10.5 mm socket (body 1), the centres |o| = 0.8 mm apart: the
  // analytic depth is |o| + r - R = 0.3 mm along o. A vertex u at angle theta from o is at depth
  // |o + r u| - R >= (|o| + r - R) - 2 |o| (1 - cos theta) (sqrt(A^2 - B) >= A - B / A), and some
  // vertex lies within one edge angle of any direction: the mesh's depth must lie in that band,
  // its normal within that angle of o's direction and its force be the law's at its depth.
  const double r = 0.010, socket_radius = 0.0105, offset = 0.0008;
  const auto mesh = std::make_shared<const forces::MeshCollisionModel>(forces::icosphere(r, 4));
  const double edge_angle = largest_edge_angle(mesh->mesh());
  const forces::SphereSurface ball{Vector3::Zero(), r, forces::Side::kSolid};
  const forces::SphereSurface socket{Vector3::Zero(), socket_radius, forces::Side::kCavity};
  const forces::ContactLaw law = forces::rahman2013_cartilage_contact();
  const MeshContactElement meshed("mesh ball in socket", {BodyId{0}, BodyId{1}}, mesh, socket, law);
  const ContactElement analytic("ball in socket", {BodyId{0}, BodyId{1}},
                                forces::make_contact_pair(ball, socket, "ball in socket"), law);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const double depth = offset + r - socket_radius;
  const double band = 2.0 * offset * (1.0 - std::cos(edge_angle));
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    std::array<ElementBodyState, kMaxElementBodies> s{};
    const Vector3 direction = Vector3(n(rng), n(rng), n(rng)).normalized();
    s[0].pose.rotation =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    s[0].pose.translation = Vector3(0.01, 0.02, -0.03) + offset * direction;
    s[1].pose.translation = Vector3(0.01, 0.02, -0.03);
    ElementLoads exact, faceted;
    analytic.evaluate(0.0, s, exact, nullptr);
    meshed.evaluate(0.0, s, faceted, nullptr);
    const forces::MeshContact& c = meshed.last_contact();
    ASSERT_TRUE(c.touching) << trial;
    EXPECT_LE(c.depth, depth + 1e-12) << trial;
    EXPECT_GE(c.depth, depth - band) << trial;
    EXPECT_LT(std::acos(std::min(1.0, -c.normal.dot(direction))), edge_angle) << trial;
    EXPECT_NEAR(faceted.magnitude_N, forces::contact_force(law, c.depth, 0.0).force, 1e-9);
    EXPECT_LE(faceted.magnitude_N, exact.magnitude_N * (1.0 + 1e-12));
    worst = std::max(worst, 1.0 - faceted.magnitude_N / exact.magnitude_N);
    // Equal and opposite on the two bodies.
    EXPECT_LT((faceted.force[0] + faceted.force[1]).norm(), 1e-12 * faceted.magnitude_N);
  }
  std::printf(
      "icosphere (%zu triangles, edge angle %.2f deg) in a socket: analytic %.4f N, force "
      "low by at most %.2f %% (band %.2e m of %.2e m)\n",
      mesh->mesh().triangles.size(), edge_angle * 180.0 / M_PI,
      forces::contact_force(law, depth, 0.0).force, 100.0 * worst, band, depth);
}

TEST(MeshContactElement, JacobianMatchesFiniteDifferences) {
  // Against an analytic socket the Jacobian is exact (the deepest vertex against the socket's
  // signed distance, mesh_contact_element.hpp): every column against central differences, with
  // both bodies moving and turning (no vertex switch within the step).
  const auto mesh = std::make_shared<const forces::MeshCollisionModel>(forces::icosphere(0.01, 3));
  const forces::SphereSurface socket{Vector3(0.0003, 0.0, 0.0), 0.0105, forces::Side::kCavity};
  const MeshContactElement e("mesh ball in socket", {BodyId{0}, BodyId{1}}, mesh, socket,
                             forces::rahman2013_cartilage_contact());
  std::array<ElementBodyState, kMaxElementBodies> s{};
  s[0].pose.rotation = Eigen::AngleAxisd(0.3, Vector3(1, 2, 0.5).normalized()).toRotationMatrix();
  s[0].pose.translation = Vector3(0.0002, -0.0007, 0.0003);
  s[0].twist.angular = Vector3(0.5, -0.2, 0.3);
  s[0].twist.linear = Vector3(0.002, 0.001, -0.003);
  s[1].pose.rotation = Eigen::AngleAxisd(-0.2, Vector3(0, 1, 1).normalized()).toRotationMatrix();
  s[1].twist.angular = Vector3(-0.1, 0.4, 0.2);
  s[1].twist.linear = Vector3(-0.001, 0.003, 0.002);
  ElementLoads loads;
  ElementJacobian jacobian;
  e.evaluate(0.0, s, loads, &jacobian);
  ASSERT_GT(loads.magnitude_N, 0.0);
  const double h = 1e-8;
  double scale = 0.0, worst = 0.0;
  for (int c = 0; c < 2 * kElementStateSize; ++c) {
    ElementLoads l[2];
    for (int side = 0; side < 2; ++side) {
      auto p = s;
      const double step = side == 0 ? h : -h;
      const int body = c / kElementStateSize, part = (c % kElementStateSize) / 3, k = c % 3;
      ElementBodyState& b = p[body];
      if (part == 0) b.pose.translation[k] += step;
      if (part == 1)
        b.pose.rotation =
            Eigen::AngleAxisd(step, Vector3::Unit(k)).toRotationMatrix() * b.pose.rotation;
      if (part == 2) b.twist.linear[k] += step;
      if (part == 3) b.twist.angular[k] += step;
      e.evaluate(0.0, p, l[side], nullptr);
    }
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 3; ++k) {
        const double fd_force = (l[0].force[i][k] - l[1].force[i][k]) / (2 * h);
        const double fd_moment = (l[0].moment[i][k] - l[1].moment[i][k]) / (2 * h);
        scale = std::max({scale, std::abs(fd_force), std::abs(fd_moment)});
        worst = std::max({worst, std::abs(jacobian(6 * i + k, c) - fd_force),
                          std::abs(jacobian(6 * i + 3 + k, c) - fd_moment)});
      }
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-5 * scale);
}

TEST(MeshContactElement, IcosphereDroppedOnAPlaneBouncesWithTheAnalyticRestitution) {
  // As ForceElement.HuntCrossleySphereBouncesWithTheAnalyticRestitution, with the ball an
  // icosphere turned so that a vertex points down: the contact is that vertex, exactly the
  // sphere's lowest point, so e must be the analytic value and the books must close.
  const double mass = 0.05, radius = 0.01, k = 2.1e7, v_in = 0.5, target = 0.7;
  const double alpha = forces::hunt_crossley_alpha_for_restitution(target, v_in);
  forces::TriangleMesh sphere = forces::icosphere(radius, 3);
  const Eigen::Matrix3d turn =
      Eigen::Quaterniond::FromTwoVectors(sphere.vertices[0], -Vector3::UnitY()).toRotationMatrix();
  std::vector<Eigen::Vector3d> vertices;
  for (const Eigen::Vector3d& v : sphere.vertices) vertices.push_back(turn * v);
  const auto mesh = std::make_shared<const forces::MeshCollisionModel>(
      forces::make_mesh(vertices, sphere.triangles, "turned icosphere"));
  ForwardModel m;
  const BodyId ball = testing::add_ball_on_vertical_slide(m, mass);
  m.add_force_element(std::make_shared<MeshContactElement>(
      "mesh ball on floor", std::vector<BodyId>{ball, kGround}, mesh,
      forces::PlaneSurface{Vector3::Zero(), Vector3::UnitY()},
      forces::hunt_crossley_law(k, 1.5, alpha)));
  const testing::Bounce bounce = testing::drop_on_floor(m, radius, v_in);
  const double v_out = bounce.v_out, worst_books = bounce.worst_books, e0 = bounce.e0;
  ASSERT_TRUE(bounce.left) << "the ball never left the floor";
  const double e_exact = forces::hunt_crossley_restitution(alpha, v_in);
  std::printf(
      "icosphere on a plane through the engine: e = %.6f, analytic %.6f; books %.2e of E0\n",
      v_out / v_in, e_exact, worst_books / e0);
  EXPECT_NEAR(v_out / v_in, e_exact, 2e-4);
  EXPECT_LT(worst_books, 1e-4 * e0);
}

TEST(MeshContactElement, BadPairsAreRejected) {
  const auto mesh = std::make_shared<const forces::MeshCollisionModel>(forces::icosphere(0.01, 1));
  forces::PolynomialSurface patch;
  patch.degree = 1;
  EXPECT_THROW(MeshContactElement("patch", {BodyId{0}, BodyId{1}}, mesh, patch,
                                  forces::rahman2013_cartilage_contact()),
               InputError);
  EXPECT_THROW(MeshContactElement("one body", {BodyId{0}, BodyId{0}}, mesh, forces::PlaneSurface{},
                                  forces::rahman2013_cartilage_contact()),
               std::invalid_argument);
}

}  // namespace
}  // namespace jointload::dynamics
