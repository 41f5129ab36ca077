// Wrapping paths (forces/wrapping.hpp): the cylinder against a hand-computed geodesic and an
// optimality check; the ellipsoid against the great circle of a sphere, the ellipse arc of a
// principal plane (quadrature) and the cylinder's helix on a long ellipsoid; length rates against
// finite differences; spheroids in general position against Clairaut's quadrature; Jet derivatives
// against the envelope directions.
#include "forces/wrapping.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

#include "common/error.hpp"

namespace jointload::forces {
namespace {

using Eigen::Vector3d;
const double kPi = 3.14159265358979323846;

RigidPose<double> pose(const Eigen::Matrix3d& r, const Vector3d& t) {
  RigidPose<double> p;
  p.rotation = r;
  p.translation = t;
  return p;
}
const RigidPose<double> kIdentity;

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

TEST(CylinderWrap, HandComputedGeodesic) {
  // r = 10 mm about z; P = (20, 0, 0) mm, Q = (-20, 0, 30) mm, counter-clockwise.
  // beta = acos(10 / 20) = 60 deg each side, arc 180 - 120 = 60 deg = pi / 3;
  // tangents sqrt(20^2 - 10^2) = 17.3205 mm; unrolled s = 2 x 17.3205 + 10 pi / 3 = 45.1130 mm;
  // L = sqrt(45.1130^2 + 30^2) = 54.1773 mm. T1 at 60 deg, height 30 x 17.3205 / 45.1130.
  const WrapCylinder c{Vector3d::Zero(), Vector3d::UnitZ(), 0.010, +1};
  WrapPath<double> path;
  ASSERT_EQ(wrap_cylinder(c, kIdentity, Vector3d(0.020, 0, 0), Vector3d(-0.020, 0, 0.030), path),
            WrapStatus::kOk);
  EXPECT_TRUE(path.wraps);
  const double s = 2.0 * std::sqrt(300.0) * 1e-3 + 0.010 * kPi / 3.0;
  EXPECT_NEAR(s, 0.0451130, 1e-7);
  const double length = std::sqrt(s * s + 0.03 * 0.03);
  EXPECT_NEAR(length, 0.0541773, 1e-7);
  EXPECT_NEAR(path.length, length, 1e-15);
  EXPECT_NEAR(path.arc_angle, kPi / 3.0, 1e-15);
  const double z1 = 0.03 * std::sqrt(300.0) * 1e-3 / s;
  EXPECT_LT((path.tangent_origin - Vector3d(0.005, 0.005 * std::sqrt(3.0), z1)).norm(), 1e-15);
  EXPECT_LT((path.tangent_insertion - Vector3d(-0.005, 0.005 * std::sqrt(3.0), 0.03 - z1)).norm(),
            1e-15);
  // The pieces add up: two straight segments and the helix.
  const double pieces = (Vector3d(0.020, 0, 0) - path.tangent_origin).norm() + path.surface_length +
                        (Vector3d(-0.020, 0, 0.030) - path.tangent_insertion).norm();
  EXPECT_NEAR(pieces, length, 1e-15);
  // The envelope directions are the segments' directions.
  EXPECT_LT(
      (path.direction_origin - (Vector3d(0.020, 0, 0) - path.tangent_origin).normalized()).norm(),
      1e-14);
  EXPECT_LT((path.direction_insertion -
             (Vector3d(-0.020, 0, 0.030) - path.tangent_insertion).normalized())
                .norm(),
            1e-14);
  // The other way round is as long here (symmetric), and the automatic choice takes one of them.
  WrapPath<double> cw, automatic;
  wrap_cylinder(WrapCylinder{Vector3d::Zero(), Vector3d::UnitZ(), 0.010, -1}, kIdentity,
                Vector3d(0.020, 0, 0), Vector3d(-0.020, 0, 0.030), cw);
  EXPECT_NEAR(cw.length, length, 1e-15);
  EXPECT_LT(cw.tangent_origin[1], 0.0);
}

// Length of P -> C(phi1, z1) -> helix -> C(phi2, z2) -> Q for any tangent points (phi2 > phi1).
double path_through(const Vector3d& p, const Vector3d& q, double r, double phi1, double z1,
                    double phi2, double z2) {
  const Vector3d c1(r * std::cos(phi1), r * std::sin(phi1), z1);
  const Vector3d c2(r * std::cos(phi2), r * std::sin(phi2), z2);
  return (p - c1).norm() + std::hypot(r * (phi2 - phi1), z2 - z1) + (q - c2).norm();
}

TEST(CylinderWrap, NoNeighbouringPathIsShorter) {
  // An asymmetric case: the closed form must be a minimum of the length over the four tangent-
  // point coordinates (an independent check of the unrolling argument).
  const double r = 0.008;
  const Vector3d p(0.015, -0.006, -0.01), q(-0.011, 0.019, 0.025);
  WrapPath<double> path;
  ASSERT_EQ(
      wrap_cylinder(WrapCylinder{Vector3d::Zero(), Vector3d::UnitZ(), r, 0}, kIdentity, p, q, path),
      WrapStatus::kOk);
  ASSERT_TRUE(path.wraps);
  const double phi1 = std::atan2(path.tangent_origin[1], path.tangent_origin[0]);
  double phi2 = std::atan2(path.tangent_insertion[1], path.tangent_insertion[0]);
  if (phi2 < phi1) phi2 += 2 * kPi;
  const double z1 = path.tangent_origin[2], z2 = path.tangent_insertion[2];
  EXPECT_NEAR(path_through(p, q, r, phi1, z1, phi2, z2), path.length, 1e-15);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double e = 1e-3 * (i % 5 + 1);
    EXPECT_GT(path_through(p, q, r, phi1 + e * d(rng), z1 + r * e * d(rng), phi2 + e * d(rng),
                           z2 + r * e * d(rng)),
              path.length - 1e-15);
  }
}

TEST(CylinderWrap, DirectionSemanticsAndTheAnnularArc) {
  const WrapCylinder shortest{Vector3d::Zero(), Vector3d::UnitZ(), 0.01, 0};
  WrapPath<double> path;
  // Clears the cylinder: straight.
  wrap_cylinder(shortest, kIdentity, Vector3d(0.02, 0.015, 0), Vector3d(-0.02, 0.015, 0), path);
  EXPECT_FALSE(path.wraps);
  EXPECT_NEAR(path.length, 0.04, 1e-15);
  // The same segment passes on the counter-clockwise side (the axis on its left): a fixed
  // counter-clockwise wrap does not touch, a fixed clockwise wrap must go round the far side.
  WrapCylinder fixed = shortest;
  fixed.direction = -1;
  wrap_cylinder(fixed, kIdentity, Vector3d(0.02, 0.015, 0), Vector3d(-0.02, 0.015, 0), path);
  EXPECT_TRUE(path.wraps);
  const double beta_side = std::acos(0.01 / 0.025);
  EXPECT_NEAR(path.arc_angle, 2 * kPi - 2 * std::atan2(0.02, 0.015) - 2 * beta_side, 1e-14);
  fixed.direction = +1;
  wrap_cylinder(fixed, kIdentity, Vector3d(0.02, 0.015, 0), Vector3d(-0.02, 0.015, 0), path);
  EXPECT_FALSE(path.wraps);
  // Annular ligament: ends 0.5 mm off the surface at 135 and 225 deg, held clockwise round the
  // 270 deg away from the notch: arc = 270 deg - 2 acos(10 / 10.5).
  const double r = 0.01, d = 0.0105;
  const Vector3d p(d * std::cos(0.75 * kPi), d * std::sin(0.75 * kPi), 0.0);
  const Vector3d q(d * std::cos(1.25 * kPi), d * std::sin(1.25 * kPi), 0.002);
  wrap_cylinder(WrapCylinder{Vector3d::Zero(), Vector3d::UnitZ(), r, -1}, kIdentity, p, q, path);
  const double beta = std::acos(r / d);
  EXPECT_NEAR(path.arc_angle, 1.5 * kPi - 2 * beta, 1e-14);
  const double s = 2 * std::sqrt(d * d - r * r) + r * (1.5 * kPi - 2 * beta);
  EXPECT_NEAR(path.length, std::hypot(s, 0.002), 1e-15);
  // An end inside the obstacle.
  EXPECT_EQ(wrap_cylinder(shortest, kIdentity, Vector3d(0.005, 0, 0), q, path),
            WrapStatus::kEndpointInside);
}

TEST(EllipsoidWrap, SphereAgainstTheGreatCircle) {
  // Sphere R = 10 mm: the path lies in the plane of P, Q and the centre; L = t_P + t_Q +
  // R (gamma - acos(R / |P|) - acos(R / |Q|)), gamma the angle between P and Q.
  const double radius = 0.01;
  WrapEllipsoid sphere;
  sphere.radii = Vector3d::Constant(radius);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d frame = random_rotation(rng);
    const double gamma = 2.3 + 0.03 * trial;  // rad, > acos(R / |P|) + acos(R / |Q|): it wraps
    const double dp = 0.015 + 0.0005 * trial, dq = 0.025 - 0.0003 * trial;
    const Vector3d p = frame * Vector3d(dp, 0, 0);
    const Vector3d q = frame * Vector3d(dq * std::cos(gamma), dq * std::sin(gamma), 0);
    EllipsoidWrapData data;
    WrapPath<double> path;
    const RigidPose<double> placed = pose(random_rotation(rng), Vector3d(0.1, 0.2, 0.3));
    ASSERT_EQ(wrap_ellipsoid(sphere, data, placed, Vector3d(placed.to_world(p)),
                             Vector3d(placed.to_world(q)), path),
              WrapStatus::kOk);
    ASSERT_TRUE(path.wraps);
    const double expected = std::sqrt(dp * dp - radius * radius) +
                            std::sqrt(dq * dq - radius * radius) +
                            radius * (gamma - std::acos(radius / dp) - std::acos(radius / dq));
    EXPECT_NEAR(path.length, expected, 1e-9 * expected) << trial;
  }
}

TEST(EllipsoidWrap, PrincipalPlanePathAgainstTheEllipseArc) {
  // Ellipsoid 12 x 7 x 15 mm; P and Q in its x-y principal plane, where the geodesic is the
  // section ellipse x^2/a^2 + y^2/b^2 = 1. Tangent point from P: a cos u x_P / a^2 + b sin u y_P /
  // b^2 = 1 on the side the path takes; arc length by Simpson's rule on sqrt(a^2 sin^2 +
  // b^2 cos^2), 20000 intervals.
  const double a = 0.012, b = 0.007;
  WrapEllipsoid e;
  e.radii = Vector3d(a, b, 0.015);  // the plane is normal to the longest axis: a stable geodesic
  const Vector3d p(0.02, 0.004, 0.0), q(-0.016, 0.006, 0.0);
  auto tangent_parameter = [&](const Vector3d& x, double pick) {
    // (x_P / a) cos u + (y_P / b) sin u = 1
    const double A = x[0] / a, B = x[1] / b;
    const double base = std::atan2(B, A), spread = std::acos(1.0 / std::hypot(A, B));
    return base + pick * spread;
  };
  // The segment passes above the centre, so the path goes round the +y side: from P the tangent
  // point of larger u, from Q that of smaller u.
  const double u1 = tangent_parameter(p, +1.0), u2 = tangent_parameter(q, -1.0);
  ASSERT_LT(u1, u2);
  auto speed = [&](double u) { return std::hypot(a * std::sin(u), b * std::cos(u)); };
  const int n = 20000;
  double arc = speed(u1) + speed(u2);
  for (int i = 1; i < n; ++i) arc += (i % 2 ? 4.0 : 2.0) * speed(u1 + (u2 - u1) * i / n);
  arc *= (u2 - u1) / n / 3.0;
  const Vector3d t1(a * std::cos(u1), b * std::sin(u1), 0),
      t2(a * std::cos(u2), b * std::sin(u2), 0);
  const double expected = (p - t1).norm() + arc + (q - t2).norm();
  EllipsoidWrapData data;
  WrapPath<double> path;
  ASSERT_EQ(wrap_ellipsoid(e, data, kIdentity, p, q, path), WrapStatus::kOk);
  ASSERT_TRUE(path.wraps);
  EXPECT_NEAR(path.length, expected, 1e-8 * expected);
  EXPECT_LT((path.tangent_origin - t1).norm(), 1e-7);
  EXPECT_LT((path.tangent_insertion - t2).norm(), 1e-7);
}

TEST(EllipsoidWrap, LongEllipsoidAgainstTheCylinderHelix) {
  // Radii 10 mm x 10 mm x 10 m about z: near z = 0 it is the 10 mm cylinder to (z / c)^2 ~ 1e-5
  // in radius; the path (a helix on the cylinder) must agree within that.
  WrapEllipsoid e;
  e.radii = Vector3d(0.01, 0.01, 10.0);
  const Vector3d p(0.018, -0.004, -0.012), q(-0.013, 0.017, 0.02);
  WrapPath<double> cylinder_path, ellipsoid_path;
  wrap_cylinder(WrapCylinder{Vector3d::Zero(), Vector3d::UnitZ(), 0.01, 0}, kIdentity, p, q,
                cylinder_path);
  EllipsoidWrapData data;
  ASSERT_EQ(wrap_ellipsoid(e, data, kIdentity, p, q, ellipsoid_path), WrapStatus::kOk);
  ASSERT_TRUE(cylinder_path.wraps && ellipsoid_path.wraps);
  EXPECT_NEAR(ellipsoid_path.length, cylinder_path.length, 1e-6 * cylinder_path.length);
  EXPECT_LT((ellipsoid_path.tangent_origin - cylinder_path.tangent_origin).norm(), 1e-6);
}

// Simpson's rule on [x0, x1] with n (even) intervals.
template <typename F>
double simpson(const F& f, double x0, double x1, int n) {
  double sum = f(x0) + f(x1);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(x0 + (x1 - x0) * i / n);
  return sum * (x1 - x0) / n / 3.0;
}

TEST(EllipsoidWrap, SpheroidsAgainstClairautsQuadrature) {
  // An independent numerical geodesic for a prolate and an oblate spheroid (radii a, a, c about
  // z), in a general position (not a principal plane). On a surface of revolution every geodesic
  // keeps Clairaut's constant h = (x x t) . e_z (= rho sin psi), and so does a straight line; the
  // whole wrapped path therefore has one h, from either end segment. With the parametric latitude
  // beta (rho = a cos beta, z = c sin beta) and no turning point on the way (h < rho), the geodesic
  // from latitude beta1 to beta2 has length  int sqrt(a^2 sin^2 + c^2 cos^2) / sqrt(1 - h^2 /
  // rho^2) dbeta  and sweeps the longitude  int h / rho^2 (the same integrand) dbeta  (Simpson,
  // 20000 intervals). The shooting's path must agree in h at both ends, in the longitude its
  // tangent points are apart, and in its surface length; its length derivatives must be the
  // finite differences.
  struct Case {
    const char* name;
    double a, c;
    Vector3d p, q;
  };
  const Case cases[] = {
      {"prolate", 0.008, 0.014, Vector3d(0.018, 0.004, 0.012), Vector3d(-0.015, 0.005, -0.011)},
      {"oblate", 0.012, 0.007, Vector3d(0.017, -0.003, 0.010), Vector3d(-0.016, 0.006, -0.008)}};
  // RK4 along the geodesic: the default 32 steps and 8 times as many, where the error must be
  // ~8^4 times smaller (relative tolerance `tol` on the surface length, the end point's distance
  // from the surface and Clairaut's constant).
  std::mt19937 rng(23);
  for (const auto& [steps, tol] : {std::pair{32, 1e-7}, std::pair{256, 1e-10}})
    for (const Case& k : cases) {
      WrapEllipsoid e;
      e.radii = Vector3d(k.a, k.a, k.c);
      e.steps = steps;
      // Place the spheroid anywhere: the checks are made in its own frame.
      const Eigen::Matrix3d r = random_rotation(rng);
      const RigidPose<double> placed = pose(r, Vector3d(0.05, -0.02, 0.1));
      EllipsoidWrapData data;
      WrapPath<double> path;
      ASSERT_EQ(wrap_ellipsoid(e, data, placed, Vector3d(placed.to_world(k.p)),
                               Vector3d(placed.to_world(k.q)), path),
                WrapStatus::kOk)
          << k.name;
      ASSERT_TRUE(path.wraps) << k.name;
      const Vector3d t1 = placed.to_body(path.tangent_origin);
      const Vector3d t2 = placed.to_body(path.tangent_insertion);
      const Vector3d forward1 = -(r.transpose() * path.direction_origin);  // along the path at T1
      const Vector3d forward2 = r.transpose() * path.direction_insertion;  // along the path at T2
      // Tangent points on the surface, the end segments tangent to it.
      for (const Vector3d& t : {t1, t2})
        EXPECT_NEAR(std::pow(t.head<2>().norm() / k.a, 2) + std::pow(t[2] / k.c, 2), 1.0, tol);
      const auto h_of = [](const Vector3d& x, const Vector3d& t) { return x.cross(t)[2]; };
      const double h = h_of(t1, forward1);
      EXPECT_NEAR(h_of(k.p, forward1), h, 1e-15) << k.name;  // the straight segment keeps h
      EXPECT_NEAR(h_of(t2, forward2), h, tol * k.a) << k.name << ": Clairaut's constant";
      const auto latitude = [&](const Vector3d& x) {
        return std::atan2(x[2] / k.c, x.head<2>().norm() / k.a);
      };
      const double beta1 = latitude(t1), beta2 = latitude(t2);
      const double rho_min = k.a * std::min(std::cos(beta1), std::cos(beta2));
      ASSERT_LT(std::abs(h), 0.99 * rho_min) << k.name << ": no turning point on the way";
      EXPECT_GT(forward1[2] * (beta2 - beta1), 0.0)
          << k.name << ": the path heads to T2's latitude";
      const auto speed = [&](double beta) {
        const double rho = k.a * std::cos(beta);
        return std::hypot(k.a * std::sin(beta), k.c * std::cos(beta)) /
               std::sqrt(1.0 - h * h / (rho * rho));
      };
      const double lo = std::min(beta1, beta2), hi = std::max(beta1, beta2);
      const double arc = simpson(speed, lo, hi, 20000);
      const double sweep =
          simpson([&](double beta) { return h / std::pow(k.a * std::cos(beta), 2) * speed(beta); },
                  lo, hi, 20000);
      double apart = std::atan2(t2[1], t2[0]) - std::atan2(t1[1], t1[0]);
      apart = std::remainder(apart, 2.0 * kPi);
      std::printf(
          "%s, %d steps: surface %.10f mm (quadrature %.10f, relative error %.1e), "
          "longitude %.10f rad (%.10f), h %.6f mm\n",
          k.name, steps, path.surface_length * 1e3, arc * 1e3,
          std::abs(path.surface_length / arc - 1.0), apart, sweep, h * 1e3);
      EXPECT_NEAR(apart, sweep, 10.0 * tol) << k.name;
      EXPECT_NEAR(path.surface_length, arc, tol * arc) << k.name;
      EXPECT_NEAR(path.length, (k.p - t1).norm() + arc + (k.q - t2).norm(), tol * path.length)
          << k.name;
      // dL/dP and dL/dQ (the envelope directions) against central differences of the length.
      for (int i = 0; i < 6; ++i) {
        Vector3d p1 = k.p, p2 = k.p, q1 = k.q, q2 = k.q;
        (i < 3 ? p1[i] : q1[i - 3]) += 1e-7;
        (i < 3 ? p2[i] : q2[i - 3]) -= 1e-7;
        WrapPath<double> plus, minus;
        EllipsoidWrapData d1 = data, d2 = data;
        ASSERT_EQ(wrap_ellipsoid(e, d1, kIdentity, p1, q1, plus), WrapStatus::kOk);
        ASSERT_EQ(wrap_ellipsoid(e, d2, kIdentity, p2, q2, minus), WrapStatus::kOk);
        const Vector3d direction =
            r.transpose() * (i < 3 ? path.direction_origin : path.direction_insertion);
        EXPECT_NEAR((plus.length - minus.length) / 2e-7, direction[i % 3], 1e-6) << k.name << i;
      }
    }
}

struct Motion {
  RigidPose<double> obstacle;
  RigidTwist<double> obstacle_twist;
  Vector3d p, vp, q, vq;
};

Motion random_motion(std::mt19937& rng, const Vector3d& p, const Vector3d& q) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m;
  m.obstacle = pose(random_rotation(rng), Vector3d(0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng)));
  m.obstacle_twist.angular = Vector3d(u(rng), u(rng), u(rng)) * 3.0;
  m.obstacle_twist.linear = Vector3d(u(rng), u(rng), u(rng)) * 0.05;
  m.p = m.obstacle.to_world(p);
  m.q = m.obstacle.to_world(q);
  m.vp = Vector3d(u(rng), u(rng), u(rng)) * 0.05;
  m.vq = Vector3d(u(rng), u(rng), u(rng)) * 0.05;
  return m;
}

Motion advanced(const Motion& m, double t) {
  Motion out = m;
  const Vector3d& w = m.obstacle_twist.angular;
  out.obstacle.rotation =
      Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix() * m.obstacle.rotation;
  out.obstacle.translation += m.obstacle_twist.linear * t;
  out.p += m.vp * t;
  out.q += m.vq * t;
  return out;
}

TEST(Wrapping, LengthRatesMatchFiniteDifferences) {
  std::mt19937 rng(17);
  const WrapCylinder cylinder{Vector3d::Zero(), Vector3d(0, 0.6, 0.8), 0.01, 0};
  WrapEllipsoid ellipsoid;
  ellipsoid.radii = Vector3d(0.012, 0.008, 0.01);
  ellipsoid.axes = Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const std::vector<std::pair<Vector3d, Vector3d>> ends = {
      {Vector3d(0.02, 0.003, -0.004), Vector3d(-0.021, 0.006, 0.01)},  // wraps
      {Vector3d(0.02, 0.03, -0.004), Vector3d(-0.021, 0.028, 0.01)}};  // clear
  for (const auto& [p, q] : ends) {
    for (int trial = 0; trial < 10; ++trial) {
      const Motion m = random_motion(rng, p, q);
      const double h = 1e-7;
      WrapPath<double> now, plus, minus;
      wrap_cylinder(cylinder, m.obstacle, m.p, m.q, now);
      wrap_cylinder(cylinder, advanced(m, h).obstacle, advanced(m, h).p, advanced(m, h).q, plus);
      wrap_cylinder(cylinder, advanced(m, -h).obstacle, advanced(m, -h).p, advanced(m, -h).q,
                    minus);
      const double fd = (plus.length - minus.length) / (2 * h);
      EXPECT_NEAR(path_length_rate(now, m.obstacle, m.obstacle_twist, m.vp, m.vq), fd, 1e-8)
          << "cylinder " << now.wraps;
      EllipsoidWrapData data;
      ASSERT_EQ(wrap_ellipsoid(ellipsoid, data, m.obstacle, m.p, m.q, now), WrapStatus::kOk);
      ASSERT_EQ(wrap_ellipsoid(ellipsoid, data, advanced(m, h).obstacle, advanced(m, h).p,
                               advanced(m, h).q, plus),
                WrapStatus::kOk);
      ASSERT_EQ(wrap_ellipsoid(ellipsoid, data, advanced(m, -h).obstacle, advanced(m, -h).p,
                               advanced(m, -h).q, minus),
                WrapStatus::kOk);
      const double fd_e = (plus.length - minus.length) / (2 * h);
      // The numeric geodesic meets the end conditions exactly, its curve only to RK4 accuracy:
      // the envelope rate holds to that accuracy.
      EXPECT_NEAR(path_length_rate(now, m.obstacle, m.obstacle_twist, m.vp, m.vq), fd_e, 1e-6)
          << "ellipsoid " << now.wraps;
    }
  }
}

TEST(Wrapping, JetDerivativesAreTheEnvelopeDirections) {
  using Jet = ceres::Jet<double, 6>;
  const Vector3d p(0.02, 0.003, -0.004), q(-0.021, 0.006, 0.01);
  Vec3<Jet> pj = p.cast<Jet>(), qj = q.cast<Jet>();
  for (int i = 0; i < 3; ++i) {
    pj[i].v[i] = 1.0;
    qj[i].v[3 + i] = 1.0;
  }
  const RigidPose<Jet> identity;
  WrapPath<Jet> jc;
  wrap_cylinder(WrapCylinder{Vector3d::Zero(), Vector3d(0, 0.6, 0.8), 0.01, 0}, identity, pj, qj,
                jc);
  WrapEllipsoid e;
  e.radii = Vector3d(0.012, 0.008, 0.01);
  EllipsoidWrapData data;
  WrapPath<Jet> je;
  ASSERT_EQ(wrap_ellipsoid(e, data, identity, pj, qj, je), WrapStatus::kOk);
  for (const WrapPath<Jet>* path : {&jc, &je}) {
    ASSERT_TRUE(path->wraps);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(path->length.v[i], path->direction_origin[i].a, 1e-6);
      EXPECT_NEAR(path->length.v[3 + i], path->direction_insertion[i].a, 1e-6);
    }
  }
  // And against finite differences of the double evaluation (ellipsoid): the length, and the
  // tangent points (the length is stationary in them, so only their derivatives show the final
  // implicit-function step).
  for (int i = 0; i < 6; ++i) {
    Vector3d p1 = p, p2 = p, q1 = q, q2 = q;
    (i < 3 ? p1[i] : q1[i - 3]) += 1e-7;
    (i < 3 ? p2[i] : q2[i - 3]) -= 1e-7;
    WrapPath<double> a, b;
    EllipsoidWrapData d1, d2;
    wrap_ellipsoid(e, d1, kIdentity, p1, q1, a);
    wrap_ellipsoid(e, d2, kIdentity, p2, q2, b);
    EXPECT_NEAR(je.length.v[i], (a.length - b.length) / 2e-7, 1e-7);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(je.tangent_origin[j].v[i], (a.tangent_origin[j] - b.tangent_origin[j]) / 2e-7,
                  1e-6);
      EXPECT_NEAR(je.tangent_insertion[j].v[i],
                  (a.tangent_insertion[j] - b.tangent_insertion[j]) / 2e-7, 1e-6);
    }
  }
}

TEST(Wrapping, WarmStartFollowsAMotionAndValidateRejectsBadObstacles) {
  WrapEllipsoid e;
  e.radii = Vector3d(0.012, 0.008, 0.01);
  EllipsoidWrapData data;
  WrapPath<double> path;
  int total = 0;
  for (int k = 0; k < 50; ++k) {
    const double a = 0.01 * k;
    const Vector3d p(0.02 * std::cos(a), 0.02 * std::sin(a), -0.004);
    ASSERT_EQ(wrap_ellipsoid(e, data, kIdentity, p, Vector3d(-0.021, 0.006, 0.01), path),
              WrapStatus::kOk);
    if (k > 0) total += data.iterations;
  }
  EXPECT_LE(total, 49 * 4);  // warm: a few Newton steps per small move
  WrapCylinder bad{Vector3d::Zero(), Vector3d(0, 0, 2), 0.01, 0};
  EXPECT_THROW(validate(bad, "annular"), InputError);
  bad.axis = Vector3d::UnitZ();
  bad.direction = 2;
  EXPECT_THROW(validate(bad, "annular"), InputError);
  e.radii[1] = 0.0;
  EXPECT_THROW(validate(e, "radial head"), InputError);
  EllipsoidWrapData fresh;
  e.radii[1] = 0.008;
  EXPECT_EQ(
      wrap_ellipsoid(e, fresh, kIdentity, Vector3d(0.001, 0, 0), Vector3d(-0.021, 0, 0), path),
      WrapStatus::kEndpointInside);
}

}  // namespace
}  // namespace jointload::forces
