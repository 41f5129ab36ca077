// Contact geometry between analytic surfaces (forces/contact_geometry.hpp) against hand-computed
// cases, a Newton projection on one of Engin's real surfaces with a constructed answer, two
// methods against each other, depth rates against finite differences of the depth along a motion,
// and Jet derivatives against finite differences.
#include "forces/contact_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "common/error.hpp"

namespace jointload::forces {
namespace {

using Eigen::Vector3d;

RigidPose<double> pose(const Eigen::Matrix3d& r, const Vector3d& t) {
  RigidPose<double> p;
  p.rotation = r;
  p.translation = t;
  return p;
}
RigidTwist<double> twist(const Vector3d& w, const Vector3d& v) {
  RigidTwist<double> t;
  t.angular = w;
  t.linear = v;
  return t;
}
const RigidTwist<double> kAtRest;

// The pose a constant twist reaches after time t (first order exact; central differences of
// anything along it are second-order accurate).
RigidPose<double> advance(const RigidPose<double>& p, const RigidTwist<double>& w, double t) {
  RigidPose<double> out = p;
  const double angle = w.angular.norm() * t;
  if (w.angular.norm() > 0.0)
    out.rotation = Eigen::AngleAxisd(angle, w.angular.normalized()).toRotationMatrix() * p.rotation;
  out.translation = p.translation + w.linear * t;
  return out;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

ContactPoint<double> solve(const ContactPairModel& m, const RigidPose<double>& pa,
                           const RigidTwist<double>& ta, const RigidPose<double>& pb,
                           const RigidTwist<double>& tb,
                           ContactStatus expected = ContactStatus::kOk) {
  ContactPairData data;
  ContactPoint<double> out;
  EXPECT_EQ(contact(m, data, pa, ta, pb, tb, out), expected);
  return out;
}

void expect_vec(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

TEST(ContactGeometry, SphereOnPlane) {
  // r = 10 mm, centre 9.5 mm above the plane z = 0, moving down at 0.1 m/s while spinning.
  const auto m = make_contact_pair(SphereSurface{Vector3d::Zero(), 0.010},
                                   PlaneSurface{Vector3d::Zero(), Vector3d::UnitZ()}, "test");
  const auto pa = pose(I, Vector3d(0.002, -0.001, 0.0095));
  const auto ta = twist(Vector3d(3.0, -2.0, 1.0), Vector3d(0.05, 0.0, -0.1));
  const ContactPoint<double> c = solve(m, pa, ta, pose(I, Vector3d::Zero()), kAtRest);
  EXPECT_TRUE(c.touching);
  EXPECT_NEAR(c.depth, 0.0005, 1e-15);
  expect_vec(c.normal, Vector3d::UnitZ(), 1e-15);
  expect_vec(c.point_a, Vector3d(0.002, -0.001, -0.0005), 1e-15);
  expect_vec(c.point_b, Vector3d(0.002, -0.001, 0.0), 1e-15);
  EXPECT_NEAR(c.depth_rate, 0.1, 1e-12);  // spin and sliding are tangent
  // The same pair the other way round: the normal flips, the depth and rate do not.
  const auto m2 = make_contact_pair(PlaneSurface{Vector3d::Zero(), Vector3d::UnitZ()},
                                    SphereSurface{Vector3d::Zero(), 0.010}, "test");
  const ContactPoint<double> c2 = solve(m2, pose(I, Vector3d::Zero()), kAtRest, pa, ta);
  EXPECT_NEAR(c2.depth, 0.0005, 1e-15);
  expect_vec(c2.normal, -Vector3d::UnitZ(), 1e-15);
  expect_vec(c2.point_a, c.point_b, 1e-15);
  EXPECT_NEAR(c2.depth_rate, 0.1, 1e-12);
  // Lifted 1 mm clear: a gap, not touching.
  const ContactPoint<double> clear =
      solve(m, pose(I, Vector3d(0, 0, 0.011)), kAtRest, pose(I, Vector3d::Zero()), kAtRest);
  EXPECT_FALSE(clear.touching);
  EXPECT_NEAR(clear.depth, -0.001, 1e-15);
}

TEST(ContactGeometry, BallInSocketAndTwoBalls) {
  // Ball r = 10 mm in a socket R = 10.2 mm, centre offset 0.3 mm along x: depth 0.1 mm at +x.
  const auto socket =
      make_contact_pair(SphereSurface{Vector3d::Zero(), 0.010},
                        SphereSurface{Vector3d(0.001, 0, 0), 0.0102, Side::kCavity}, "test");
  const auto pb = pose(I, Vector3d(-0.001, 0.0, 0.0));  // socket centre at the origin
  const ContactPoint<double> c =
      solve(socket, pose(I, Vector3d(0.0003, 0, 0)), kAtRest, pb, kAtRest);
  EXPECT_NEAR(c.depth, 0.0001, 1e-15);
  expect_vec(c.normal, -Vector3d::UnitX(), 1e-15);  // pushes the ball back to the centre
  expect_vec(c.point_a, Vector3d(0.0103, 0, 0), 1e-15);
  expect_vec(c.point_b, Vector3d(0.0102, 0, 0), 1e-15);
  // Centred: fits with 0.2 mm clearance, no contact, no error.
  const ContactPoint<double> centred =
      solve(socket, pose(I, Vector3d::Zero()), kAtRest, pb, kAtRest);
  EXPECT_FALSE(centred.touching);
  EXPECT_NEAR(centred.depth, -0.0002, 1e-15);
  // Socket as body A around the ball B: the same geometry seen from the socket.
  const auto socket_a = make_contact_pair(SphereSurface{Vector3d::Zero(), 0.0102, Side::kCavity},
                                          SphereSurface{Vector3d::Zero(), 0.010}, "test");
  const ContactPoint<double> ca =
      solve(socket_a, pose(I, Vector3d::Zero()), kAtRest, pose(I, Vector3d(0.0003, 0, 0)), kAtRest);
  EXPECT_NEAR(ca.depth, 0.0001, 1e-15);
  expect_vec(ca.normal, Vector3d::UnitX(), 1e-15);
  // Two balls, r 3 + 4 mm, centres 6.9 mm apart along (0, 0.6, 0.8).
  const auto balls = make_contact_pair(SphereSurface{Vector3d::Zero(), 0.003},
                                       SphereSurface{Vector3d::Zero(), 0.004}, "test");
  const Vector3d dir(0, 0.6, 0.8);
  const ContactPoint<double> b2 =
      solve(balls, pose(I, 0.0069 * dir), kAtRest, pose(I, Vector3d::Zero()), kAtRest);
  EXPECT_NEAR(b2.depth, 0.0001, 1e-15);
  expect_vec(b2.normal, dir, 1e-15);
  expect_vec(b2.point, 0.5 * (0.0039 + 0.004) * dir, 1e-15);
}

TEST(ContactGeometry, SphereAndCylinder) {
  // Ball r 5 mm beside a rod R 3 mm along z: centres 7.5 mm apart along x -> 0.5 mm.
  const auto rod =
      make_contact_pair(SphereSurface{Vector3d::Zero(), 0.005},
                        CylinderSurface{Vector3d::Zero(), Vector3d::UnitZ(), 0.003}, "test");
  const ContactPoint<double> c =
      solve(rod, pose(I, Vector3d(0.0075, 0, 0.02)), kAtRest, pose(I, Vector3d::Zero()), kAtRest);
  EXPECT_NEAR(c.depth, 0.0005, 1e-15);
  expect_vec(c.normal, Vector3d::UnitX(), 1e-15);
  expect_vec(c.point_b, Vector3d(0.003, 0, 0.02), 1e-15);
  // Ball r 5 mm in a bore R 5.5 mm, off the axis by 0.7 mm along y -> 0.2 mm.
  const auto bore = make_contact_pair(
      SphereSurface{Vector3d::Zero(), 0.005},
      CylinderSurface{Vector3d::Zero(), Vector3d::UnitZ(), 0.0055, Side::kCavity}, "test");
  const ContactPoint<double> b =
      solve(bore, pose(I, Vector3d(0, 0.0007, -0.01)), kAtRest, pose(I, Vector3d::Zero()), kAtRest);
  EXPECT_NEAR(b.depth, 0.0002, 1e-15);
  expect_vec(b.normal, -Vector3d::UnitY(), 1e-15);
}

TEST(ContactGeometry, UnsupportedPairsAreRejectedByName) {
  try {
    make_contact_pair(PlaneSurface{}, PlaneSurface{}, "humerus-ulna");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("humerus-ulna: plane vs plane"), std::string::npos);
  }
  EXPECT_THROW(make_contact_pair(PlaneSurface{},
                                 CylinderSurface{Vector3d::Zero(), Vector3d::UnitZ(), 0.01}, "x"),
               InputError);
  EXPECT_THROW(
      make_contact_pair(SphereSurface{Vector3d::Zero(), 0.01, Side::kCavity}, PlaneSurface{}, "x"),
      InputError);
  EXPECT_THROW(make_contact_pair(SphereSurface{Vector3d::Zero(), -0.01}, PlaneSurface{}, "x"),
               InputError);
  EXPECT_THROW(make_contact_pair(SphereSurface{Vector3d::Zero(), 0.01},
                                 PlaneSurface{Vector3d::Zero(), Vector3d(0, 0, 2)}, "x"),
               InputError);
}

// Engin & Moeinzadeh 1982 Table 2, trochlea: y = f(x, z), cm.
const std::vector<double> kTrochlea = {15.5619, 0.5426,  0.9899,  -0.3204, -0.3807,
                                       0.5668,  -0.3387, 0.1875,  0.2360,  -0.4083,
                                       -0.0320, -0.2297, -0.0243, 0.1307,  -0.0891};

// Independent evaluation in cm with the table's term order (p major, q minor).
double trochlea_cm(double x, double z) {
  double y = 0.0;
  int index = 0;
  for (int p = 0; p <= 4; ++p)
    for (int q = 0; p + q <= 4; ++q) y += kTrochlea[index++] * std::pow(x, p) * std::pow(z, q);
  return y;
}

TEST(PolynomialSurface, UnitsAndTermOrderMatchTheTable) {
  const PolynomialSurface s = polynomial_surface(kTrochlea, 1, 0, 2, 1.0, 0.01, "trochlea");
  EXPECT_EQ(s.degree, 4);
  for (double x : {-1.0, 0.3, 0.8})
    for (double z : {-0.5, 0.0, 1.1})
      EXPECT_NEAR(evaluate(s, x * 0.01, z * 0.01).f, 0.01 * trochlea_cm(x, z), 1e-14);
  EXPECT_THROW(polynomial_surface({1, 2, 3, 4}, 1, 0, 2, 1.0, 0.01, "bad"), InputError);
  EXPECT_THROW(polynomial_surface({1, 2, 3}, 1, 1, 2, 1.0, 0.01, "bad"), InputError);
  EXPECT_THROW(polynomial_surface({1, std::nan(""), 3}, 1, 0, 2, 1.0, 0.01, "bad"), InputError);
}

TEST(ContactGeometry, PolynomialVsSphereFindsAConstructedClosestPoint) {
  // On Engin's trochlea pick a point P0 and its outward normal n0 (by central differences of
  // the independent cm evaluation), put a 2.5 mm ball's centre on n0 at 2.3 mm from P0: the ball
  // penetrates 0.2 mm and its closest surface point is P0 (the trochlea's smallest radius of
  // curvature on its concave side is about 5 mm, 1 / (2 a02)). Bodies rotated and moved
  // arbitrarily; Newton starts cold.
  PolynomialSurface s = polynomial_surface(kTrochlea, 1, 0, 2, 1.0, 0.01, "trochlea");
  s.u_min = -0.015;
  s.u_max = 0.015;
  s.v_min = -0.015;
  s.v_max = 0.015;
  std::mt19937 rng(7);
  for (const auto& [x0, z0] : {std::pair{0.4, -0.3}, std::pair{-0.6, 0.5}, std::pair{0.0, 0.9}}) {
    const double h = 1e-5;
    const double fx = (trochlea_cm(x0 + h, z0) - trochlea_cm(x0 - h, z0)) / (2 * h);
    const double fz = (trochlea_cm(x0, z0 + h) - trochlea_cm(x0, z0 - h)) / (2 * h);
    const Vector3d p0 = 0.01 * Vector3d(x0, trochlea_cm(x0, z0), z0);
    const Vector3d n0 = Vector3d(-fx, 1.0, -fz).normalized();
    const Vector3d centre = p0 + 0.0023 * n0;
    const auto m = make_contact_pair(s, SphereSurface{Vector3d::Zero(), 0.0025}, "trochlea-ball");
    const RigidPose<double> pa = pose(random_rotation(rng), Vector3d(0.1, -0.2, 0.05));
    const RigidPose<double> pb = pose(random_rotation(rng), pa.to_world(centre));
    const ContactPoint<double> c = solve(m, pa, kAtRest, pb, kAtRest);
    EXPECT_NEAR(c.depth, 0.0002, 1e-9);
    expect_vec(c.point_a, pa.to_world(p0), 1e-9);
    expect_vec(c.normal, -pa.rotate_to_world(n0), 1e-8);  // B's outward normal: into the trochlea
  }
}

TEST(ContactGeometry, PolynomialPairAgreesWithPolynomialVsPlane) {
  // B: a hill f = 2 mm - (x^2 + z^2) / (2 R), R = 20 mm, material below. A: the half-space
  // above the tilted plane y = m x, written once as a degree-1 polynomial (material above,
  // outward -1) and once as a plane. Deepest point of the hill: f' = m, x* = -m R; depth
  // (f(x*) - m x*) / sqrt(1 + m^2) by hand.
  const double R = 0.020, slope = 0.3;
  PolynomialSurface hill =
      polynomial_surface({0.002, 0.0, -0.5 / R, 0.0, 0.0, -0.5 / R}, 1, 0, 2, 1.0, 1.0, "hill");
  const PolynomialSurface tilted =
      polynomial_surface({0.0, 0.0, slope}, 1, 0, 2, -1.0, 1.0, "tilted");
  const Vector3d n = Vector3d(-slope, 1.0, 0.0).normalized();
  const double x_star = -slope * R;
  const double f_star = 0.002 - x_star * x_star / (2 * R);
  const double depth = (f_star - slope * x_star) / std::sqrt(1 + slope * slope);
  std::mt19937 rng(11);
  const Eigen::Matrix3d r = random_rotation(rng);
  const RigidPose<double> body = pose(r, Vector3d(0.3, 0.1, -0.2));  // both bodies the same pose
  ContactSolveOptions options;
  options.initial_u_a = 0.001;
  const auto poly_pair = make_contact_pair(tilted, hill, "pair", options);
  const ContactPoint<double> c1 = solve(poly_pair, body, kAtRest, body, kAtRest);
  const auto plane_pair = make_contact_pair(PlaneSurface{Vector3d::Zero(), -n}, hill, "plane");
  const ContactPoint<double> c2 = solve(plane_pair, body, kAtRest, body, kAtRest);
  EXPECT_NEAR(c1.depth, depth, 1e-12);
  EXPECT_NEAR(c2.depth, depth, 1e-12);
  expect_vec(c1.point_b, body.to_world(Vector3d(x_star, f_star, 0.0)), 1e-12);
  expect_vec(c2.point_b, c1.point_b, 1e-12);
  expect_vec(c1.normal, body.rotate_to_world(n), 1e-12);  // hill's outward normal pushes A away
  expect_vec(c2.normal, c1.normal, 1e-12);
  // Coaxial dome (material above, lowest at 1.5 mm) on the hill (highest at 2 mm): 0.5 mm.
  const PolynomialSurface dome = polynomial_surface({0.0015, 0.0, 0.5 / 0.05, 0.0, 0.0, 0.5 / 0.05},
                                                    1, 0, 2, -1.0, 1.0, "dome");
  ContactSolveOptions near_axis;
  near_axis.initial_u_a = 0.002;
  near_axis.initial_v_a = -0.001;
  const ContactPoint<double> c3 =
      solve(make_contact_pair(dome, hill, "domes", near_axis), body, kAtRest, body, kAtRest);
  EXPECT_NEAR(c3.depth, 0.0005, 1e-14);
  expect_vec(c3.point_b, body.to_world(Vector3d(0, 0.002, 0)), 1e-12);
}

TEST(ContactGeometry, StatusesOutsidePatchAndWrongSide) {
  PolynomialSurface hill =
      polynomial_surface({0.002, 0.0, -25.0, 0.0, 0.0, -25.0}, 1, 0, 2, 1.0, 1.0, "hill");
  hill.u_min = -0.005;
  hill.u_max = 0.005;
  hill.v_min = -0.005;
  hill.v_max = 0.005;
  const auto m = make_contact_pair(hill, SphereSurface{Vector3d::Zero(), 0.003}, "x");
  // A ball above the hill but beyond the patch edge.
  solve(m, pose(I, Vector3d::Zero()), kAtRest, pose(I, Vector3d(0.009, 0.003, 0.0)), kAtRest,
        ContactStatus::kOutsideDomain);
  // Material on the wrong side: the same hill with material above it sees the ball from inside.
  PolynomialSurface flipped = hill;
  flipped.outward = -1.0;
  const auto w = make_contact_pair(flipped, SphereSurface{Vector3d::Zero(), 0.003}, "x");
  solve(w, pose(I, Vector3d::Zero()), kAtRest, pose(I, Vector3d(0.001, 0.0045, 0.0)), kAtRest,
        ContactStatus::kWrongSide);
}

// Every supported kind of pair in one list, placed so that they overlap a little.
struct Case {
  ContactPairModel model;
  RigidPose<double> pa, pb;
};

std::vector<Case> overlapping_cases(std::mt19937& rng) {
  const PolynomialSurface trochlea = polynomial_surface(kTrochlea, 1, 0, 2, 1.0, 0.01, "t");
  const PolynomialSurface hill =
      polynomial_surface({0.002, 0.0, -25.0, 0.0, 0.0, -25.0}, 1, 0, 2, 1.0, 1.0, "hill");
  const PolynomialSurface dome =
      polynomial_surface({0.0015, 0.0, 10.0, 0.0, 0.0, 10.0}, 1, 0, 2, -1.0, 1.0, "dome");
  const Eigen::Matrix3d ra = random_rotation(rng);
  const Vector3d ta(0.01, 0.02, -0.03);
  const RigidPose<double> pa = pose(ra, ta);
  std::vector<Case> cases;
  auto add = [&](const Surface& a, const Surface& b, const Vector3d& b_in_a) {
    cases.push_back({make_contact_pair(a, b, "case"), pa, pose(ra, pa.to_world(b_in_a))});
  };
  add(SphereSurface{Vector3d::Zero(), 0.01}, PlaneSurface{Vector3d::Zero(), Vector3d::UnitY()},
      Vector3d(0, -0.0095, 0));
  add(SphereSurface{Vector3d::Zero(), 0.01}, SphereSurface{Vector3d::Zero(), 0.0102, Side::kCavity},
      Vector3d(0.0001, -0.0003, 0.0));
  add(SphereSurface{Vector3d::Zero(), 0.005},
      CylinderSurface{Vector3d::Zero(), Vector3d(0, 0.6, 0.8), 0.003}, Vector3d(0.0078, 0, 0));
  add(hill, SphereSurface{Vector3d::Zero(), 0.004}, Vector3d(0.0005, 0.0058, -0.0003));
  add(trochlea, SphereSurface{Vector3d::Zero(), 0.003},
      Vector3d(0.004, 0.01 * trochlea_cm(0.4, -0.3) + 0.0028, -0.003));
  add(SphereSurface{Vector3d::Zero(), 0.004}, hill, Vector3d(-0.0005, -0.0058, 0.0002));
  add(hill, PlaneSurface{Vector3d::Zero(), -Vector3d::UnitY()}, Vector3d(0, 0.0015, 0));
  ContactSolveOptions options;
  options.initial_u_a = 0.001;
  cases.push_back({make_contact_pair(dome, hill, "domes", options), pa,
                   pose(ra * Eigen::AngleAxisd(0.1, Vector3d::UnitX()).toRotationMatrix(),
                        pa.to_world(Vector3d(0.0003, 0.0, 0.0002)))});
  return cases;
}

TEST(ContactGeometry, DepthRateMatchesFiniteDifferencesForEveryPairKind) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> w(-5.0, 5.0), v(-0.05, 0.05);
  for (const Case& c : overlapping_cases(rng)) {
    for (int trial = 0; trial < 5; ++trial) {
      const auto ta = twist(Vector3d(w(rng), w(rng), w(rng)), Vector3d(v(rng), v(rng), v(rng)));
      const auto tb = twist(Vector3d(w(rng), w(rng), w(rng)), Vector3d(v(rng), v(rng), v(rng)));
      ContactPairData data;
      ContactPoint<double> now, plus, minus;
      ASSERT_EQ(contact(c.model, data, c.pa, ta, c.pb, tb, now), ContactStatus::kOk)
          << surface_name(c.model.a) << " vs " << surface_name(c.model.b);
      EXPECT_TRUE(now.touching) << surface_name(c.model.a) << " vs " << surface_name(c.model.b);
      const double h = 1e-6;
      ASSERT_EQ(contact(c.model, data, advance(c.pa, ta, h), ta, advance(c.pb, tb, h), tb, plus),
                ContactStatus::kOk);
      ASSERT_EQ(contact(c.model, data, advance(c.pa, ta, -h), ta, advance(c.pb, tb, -h), tb, minus),
                ContactStatus::kOk);
      const double fd = (plus.depth - minus.depth) / (2 * h);
      EXPECT_NEAR(now.depth_rate, fd, 1e-7 + 1e-6 * std::abs(fd))
          << surface_name(c.model.a) << " vs " << surface_name(c.model.b);
    }
  }
}

TEST(ContactGeometry, JetDerivativesMatchFiniteDifferences) {
  // d (depth, point_a, normal) / d (translation of A, rotation vector of B) against central
  // differences. The depth is stationary over the contact point, so its first derivative does not
  // depend on how the point moves; the point and the normal do, through the implicit-function
  // step.
  using Jet = ceres::Jet<double, 6>;
  std::mt19937 rng(33);
  for (const Case& c : overlapping_cases(rng)) {
    RigidPose<Jet> pa = c.pa.cast<Jet>(), pb = c.pb.cast<Jet>();
    for (int i = 0; i < 3; ++i) pa.translation[i].v[i] = 1.0;
    // Rotation of B by a small rotation vector phi (world): dR = skew(phi) R.
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          Vector3d e = Vector3d::Zero();
          e[k] = 1.0;
          pb.rotation(i, j).v[3 + k] = e.cross(c.pb.rotation.col(j))[i];  // skew(e) R
        }
    ContactPairData data;
    ContactPoint<Jet> jet;
    ASSERT_EQ(contact(c.model, data, pa, RigidTwist<Jet>(), pb, RigidTwist<Jet>(), jet),
              ContactStatus::kOk);
    const std::string name =
        std::string(surface_name(c.model.a)) + " vs " + surface_name(c.model.b);
    const double h = 1e-7;
    for (int k = 0; k < 6; ++k) {
      auto at = [&](double s) {
        RigidPose<double> a = c.pa, b = c.pb;
        if (k < 3) {
          a.translation[k] += s;
        } else {
          Vector3d axis = Vector3d::Zero();
          axis[k - 3] = 1.0;
          b.rotation = Eigen::AngleAxisd(s, axis).toRotationMatrix() * b.rotation;
        }
        ContactPairData d;
        ContactPoint<double> out;
        EXPECT_EQ(contact(c.model, d, a, kAtRest, b, kAtRest, out), ContactStatus::kOk);
        return out;
      };
      const ContactPoint<double> plus = at(h), minus = at(-h);
      const double fd = (plus.depth - minus.depth) / (2 * h);
      EXPECT_NEAR(jet.depth.v[k], fd, 1e-6 * (1.0 + std::abs(fd))) << name << " k " << k;
      for (int i = 0; i < 3; ++i) {
        const double fd_point = (plus.point_a[i] - minus.point_a[i]) / (2 * h);
        const double fd_normal = (plus.normal[i] - minus.normal[i]) / (2 * h);
        EXPECT_NEAR(jet.point_a[i].v[k], fd_point, 1e-6 * (1.0 + std::abs(fd_point)))
            << name << " k " << k;
        EXPECT_NEAR(jet.normal[i].v[k], fd_normal, 1e-5 * (1.0 + std::abs(fd_normal)))
            << name << " k " << k;
      }
    }
  }
}

TEST(ContactGeometry, WarmStartConvergesInFewIterations) {
  std::mt19937 rng(2);
  const Case c = overlapping_cases(rng)[4];  // trochlea vs ball
  ContactPairData data;
  ContactPoint<double> out;
  ASSERT_EQ(contact(c.model, data, c.pa, kAtRest, c.pb, kAtRest, out), ContactStatus::kOk);
  const int cold = data.iterations;
  RigidPose<double> moved = c.pb;
  moved.translation += Vector3d(1e-5, -1e-5, 2e-5);
  ASSERT_EQ(contact(c.model, data, c.pa, kAtRest, moved, kAtRest, out), ContactStatus::kOk);
  // Quadratic convergence from a 3e-5 m offset to the 1.5e-13 m stop: 3e-5, ~1e-7, ~1e-11,
  // ~1e-19 (the step that stops it): four iterations.
  EXPECT_LE(data.iterations, 4);
  EXPECT_LT(data.iterations, cold) << cold;
}

TEST(PolynomialSurface, MovedSurfaceIsTheSameSurfaceTranslated) {
  // A cubic patch (Engin's y = f(x, z) axes) moved by (dx, dy, dz): every point of the original,
  // moved, lies on the moved field, and the patch bounds move along.
  const PolynomialSurface s = polynomial_surface(
      {0.3, -0.2, 0.5, 0.1, 0.4, -0.3, 0.2, 0.05, -0.1, 0.25}, 1, 0, 2, 1.0, 0.01, "cubic");
  PolynomialSurface bounded = s;
  bounded.u_min = -0.02;
  bounded.u_max = 0.03;
  const Eigen::Vector3d offset(0.011, -0.004, 0.007);
  const PolynomialSurface m = moved_surface(bounded, offset);
  for (double u : {-0.02, -0.005, 0.013, 0.03})
    for (double v : {-0.01, 0.0, 0.02}) {
      const Eigen::Vector3d moved = surface_point(s, u, v) + offset;
      EXPECT_NEAR(evaluate(m, moved[0], moved[2]).f, moved[1], 1e-15) << u << " " << v;
    }
  EXPECT_DOUBLE_EQ(m.u_min, -0.02 + 0.011);
  EXPECT_DOUBLE_EQ(m.u_max, 0.03 + 0.011);
}

}  // namespace
}  // namespace jointload::forces
