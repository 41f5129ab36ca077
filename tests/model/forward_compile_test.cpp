// The forward side of the model description (model/forward_compile.hpp) and the generic runner
// (dynamics/simulation.hpp): closed forms (a physical pendulum's exact period, a mass on a
// coordinate spring with the trapezoidal rule's exact discrete frequency and energy), the same
// trajectories as the models built by hand in tests/dynamics (the double pendulum that is checked
// against Simbody there, a body sliding on a plane), the work of an applied pulse, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "common/output.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/simulation.hpp"
#include "model/compile.hpp"
#include "model/forward_compile.hpp"
#include "tests/dynamics/integrate.hpp"
#include "tests/dynamics/test_models.hpp"

namespace jointload::model {
namespace {

namespace fs = std::filesystem;
using Eigen::VectorXd;

const std::string kSource = JOINTLOAD_SOURCE_DIR;

class ForwardCompile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("jointload_forward_compile_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text, const std::string& name = "model.yaml") const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  // The compile error's message (empty when it compiles).
  std::string error_of(const std::string& text) const {
    try {
      compile_forward_model(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

std::string number(double v) { return format_number(v); }
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

// A uniform rod of length L hinged at its upper end about z, gravity -y.
std::string pendulum_yaml(double length, double mass, double start_deg, double dt,
                          double duration) {
  return "format: jointload-model-1\nname: pendulum\ngravity_m_s2: [0, -9.81, 0]\n"
         "bodies:\n  rod:\n    mass_kg: " +
         number(mass) + "\n    mass_centre_m: [0, " + number(-length / 2) +
         ", 0]\n    inertia_kg_m2: [" + number(mass * length * length / 12) + ", 0, " +
         number(mass * length * length / 12) +
         "]\njoints:\n  hinge:\n    type: revolute\n    parent: ground\n    child: rod\n"
         "    axis: [0, 0, 1]\n    initial: {angle_deg: " +
         number(start_deg) + "}\nsimulation: {dt_s: " + number(dt) +
         ", duration_s: " + number(duration) + ", increment_tolerance: 1e-12}\n";
}

// Times of the downward zero crossings of the angle (linear between steps: the angular
// acceleration vanishes there, so the interpolation error is third order).
std::vector<double> zero_crossings(const dynamics::Simulation& s) {
  std::vector<double> out;
  for (std::size_t k = 1; k < s.samples.size(); ++k) {
    const double a = s.samples[k - 1].q[0], b = s.samples[k].q[0];
    if (a > 0.0 && b <= 0.0)
      out.push_back(s.samples[k - 1].t + (s.samples[k].t - s.samples[k - 1].t) * a / (a - b));
  }
  return out;
}

dynamics::Simulation simulated(const ForwardDescription& d) {
  dynamics::Simulation s = dynamics::simulate(d.model, d.q0, d.qd0, d.algebraic0, d.simulation);
  EXPECT_TRUE(s.ok()) << s.failure;
  return s;
}

double worst_balance_J(const dynamics::Simulation& s) {
  double worst = 0.0;
  for (const auto& sample : s.samples)
    worst = std::max(worst, std::abs(sample.balance_J(s.samples.front().energy)));
  return worst;
}

double measured_period(const std::string& path) {
  const dynamics::Simulation s = simulated(compile_forward_model(path));
  const std::vector<double> crossings = zero_crossings(s);
  EXPECT_GE(crossings.size(), 4u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST_F(ForwardCompile, PendulumPeriodIsTheExactEllipticOneToSecondOrder) {
  const double length = 0.8, mass = 1.5, g = 9.81, d = length / 2;
  const double pivot_inertia = mass * length * length / 3;
  const double small_angle_period = 2 * M_PI * std::sqrt(pivot_inertia / (mass * g * d));
  const double start = 30.0 * M_PI / 180.0;
  // T = 4 sqrt(I / (m g d)) K(sin(theta0 / 2)) (Landau & Lifshitz, Mechanics, section 11).
  const double exact =
      4 * std::sqrt(pivot_inertia / (mass * g * d)) * std::comp_ellint_1(std::sin(start / 2));
  const double coarse = measured_period(write(pendulum_yaml(length, mass, 30, 2e-3, 6), "p1.yaml"));
  const double fine = measured_period(write(pendulum_yaml(length, mass, 30, 1e-3, 6), "p2.yaml"));
  const double coarse_error = std::abs(coarse - exact) / exact;
  const double fine_error = std::abs(fine - exact) / exact;
  std::printf("pendulum 30 deg: exact T = %.9f s (small-angle %.9f); dt 2 ms: %.3e, 1 ms: %.3e\n",
              exact, small_angle_period, coarse_error, fine_error);
  EXPECT_LT(fine_error, 1e-5);
  EXPECT_NEAR(coarse_error / fine_error, 4.0, 0.2);  // second order
  // A 0.5 deg swing: the small-angle period (amplitude correction theta0^2/16 = 4.8e-6).
  const double small = measured_period(write(pendulum_yaml(length, mass, 0.5, 1e-3, 6), "p3.yaml"));
  EXPECT_NEAR(small / small_angle_period, 1.0, 1e-5);
}

TEST_F(ForwardCompile, PendulumEnergyIsConservedWithoutDrift) {
  const ForwardDescription d = compile_forward_model(write(pendulum_yaml(0.8, 1.5, 60, 1e-3, 10)));
  const dynamics::Simulation s = simulated(d);
  ASSERT_TRUE(s.ok());
  const double swing = 1.5 * 9.81 * 0.4 * (1 - std::cos(M_PI / 3));  // potential energy range
  double worst = 0.0, late = 0.0;
  for (const auto& sample : s.samples) {
    const double e = std::abs(sample.balance_J(s.samples.front().energy)) / swing;
    worst = std::max(worst, e);
    if (sample.t > 9.0) late = std::max(late, e);
  }
  std::printf("pendulum 60 deg, 10 s at 1 ms: largest |energy error| %.3e of m g d (1 - cos)\n",
              worst);
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(worst, 0.0);         // the trapezoidal rule is not exact on a nonlinear system
  EXPECT_GT(late, 0.5 * worst);  // bounded oscillation, not a growing drift
  EXPECT_EQ(s.samples.size(), 10001u);
}

TEST_F(ForwardCompile, MassOnCoordinateSpringHasTheTrapezoidalRulesExactFrequencyAndEnergy) {
  const double mass = 2.0, k = 800.0, dt = 5e-3;
  const std::string yaml =
      "format: jointload-model-1\nname: oscillator\n"
      "bodies:\n  block: {mass_kg: 2, inertia_kg_m2: [0.01, 0.01, 0.01]}\n"
      "joints:\n  slide:\n    type: prismatic\n    parent: ground\n    child: block\n"
      "    axis: [1, 0, 0]\n    initial: {position_m: 0.05, speed_m_s: 0}\n"
      "coordinate_springs:\n  spring: {joint: slide, stiffness_N_per_m: 800, rest_m: 0}\n"
      "simulation: {dt_s: 0.005, duration_s: 3, increment_tolerance: 1e-13}\n";
  const ForwardDescription d = compile_forward_model(write(yaml));
  const dynamics::Simulation s = simulated(d);
  ASSERT_TRUE(s.ok());
  // Trapezoidal rule on x'' = -w^2 x: x_n = A cos(n W dt) with tan(W dt / 2) = w dt / 2, and the
  // energy k x^2/2 + m v^2/2 is an exact invariant of the discrete map.
  const double w = std::sqrt(k / mass);
  const double discrete = 2.0 * std::atan(w * dt / 2.0) / dt;
  double worst_x = 0.0, worst_e = 0.0;
  const double e0 = 0.5 * k * 0.05 * 0.05;
  for (const auto& sample : s.samples) {
    worst_x = std::max(worst_x, std::abs(sample.q[0] - 0.05 * std::cos(discrete * sample.t)));
    worst_e = std::max(worst_e, std::abs(sample.energy.total() - e0) / e0);
  }
  std::printf("oscillator: |x - x_discrete| <= %.2e m, |dE|/E <= %.2e\n", worst_x, worst_e);
  EXPECT_LT(worst_x, 1e-12);
  EXPECT_LT(worst_e, 1e-12);
}

TEST_F(ForwardCompile, BundledDoublePendulumIsTheHandBuiltOneOfTheSimbodyCheck) {
  ForwardDescription d = compile_forward_model(kSource + "/data/models/double_pendulum.yaml");
  const dynamics::ForwardModel hand = dynamics::testing::double_pendulum();
  ASSERT_EQ(d.model.coordinate_count(), 6);
  EXPECT_LT((d.q0 - dynamics::testing::pendulum_q0()).norm(), 1e-15);
  EXPECT_LT((d.qd0 - dynamics::testing::pendulum_qd0()).norm(), 1e-15);
  EXPECT_LT((dynamics::mass_matrix(d.model, d.q0) - dynamics::mass_matrix(hand, d.q0)).norm(),
            1e-15);
  // Integrated as tests/dynamics integrates the hand-built model (ForwardSystem<6, 0>).
  const double dt = 1e-3;
  const int steps = 1000;
  std::vector<VectorXd> by_hand;
  dynamics::testing::integrate<6, 0>(
      hand, dynamics::testing::pendulum_q0(), dynamics::testing::pendulum_qd0(), dt, steps, -1.0,
      [&](double, const VectorXd& q, const VectorXd&, const VectorXd&) { by_hand.push_back(q); });
  d.simulation.dt_s = dt;
  d.simulation.duration_s = steps * dt;
  d.simulation.increment_tolerance = 1e-12;
  const dynamics::Simulation s = simulated(d);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.samples.size(), by_hand.size() + 1);
  double worst = 0.0;
  for (std::size_t k = 0; k < by_hand.size(); ++k)
    worst = std::max(worst, (s.samples[k + 1].q - by_hand[k]).cwiseAbs().maxCoeff());
  std::printf("double pendulum, YAML (padded 6+6 system) vs by hand (6+0): max |dq| %.2e rad\n",
              worst);
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(s.padded_coordinates, 6);
}

TEST_F(ForwardCompile, BodySlidingOnAPlaneMatchesTheHandBuiltOne) {
  VectorXd q0, qd0;
  dynamics::testing::sliding_start(false, q0, qd0);
  const dynamics::testing::LinkData a = dynamics::testing::link1();
  const Eigen::Matrix3d& i = a.inertia;
  const std::string yaml =
      "format: jointload-model-1\nname: slider\ngravity_m_s2: [0, -9.81, 0]\n"
      "bodies:\n  block:\n    mass_kg: " +
      number(a.mass) + "\n    inertia_kg_m2: [" + vec(i.row(0)) + ", " + vec(i.row(1)) + ", " +
      vec(i.row(2)) +
      "]\npoints:\n  P: {body: block, at_m: " + vec(dynamics::testing::slider_point()) +
      "}\njoints:\n  free:\n    type: free\n    parent: ground\n    child: block\n"
      "    sequence: BodyXYZ\n    initial:\n      position_m: " +
      vec(q0.head<3>()) + "\n      angles_rad: " + vec(q0.tail<3>()) +
      "\n      velocity_m_s: " + vec(qd0.head<3>()) + "\n      rates_rad_s: " + vec(qd0.tail<3>()) +
      "\nconstraints:\n  - {name: floor, type: point_on_plane, point: P, normal: [0, 1, 0]}\n";
  ForwardDescription d = compile_forward_model(write(yaml));
  ASSERT_EQ(d.model.algebraic_count(), 1);
  const double dt = 1e-3;
  const int steps = 800;
  std::vector<VectorXd> q_hand, lambda_hand;
  dynamics::testing::integrate<6, 1>(
      dynamics::testing::sliding_body(false), q0, qd0, dt, steps, -1.0,
      [&](double, const VectorXd& q, const VectorXd&, const VectorXd& l) {
        q_hand.push_back(q);
        lambda_hand.push_back(l);
      });
  d.simulation.dt_s = dt;
  d.simulation.duration_s = steps * dt;
  d.simulation.increment_tolerance = 1e-12;
  const dynamics::Simulation s = simulated(d);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.samples.size(), q_hand.size() + 1);
  double worst_q = 0.0, worst_lambda = 0.0, worst_height = 0.0, peak_force = 0.0;
  for (std::size_t k = 0; k < q_hand.size(); ++k) {
    const auto& sample = s.samples[k + 1];
    worst_q = std::max(worst_q, (sample.q - q_hand[k]).cwiseAbs().maxCoeff());
    worst_lambda = std::max(worst_lambda, std::abs(sample.algebraic[0] - lambda_hand[k][0]));
    worst_height =
        std::max(worst_height, std::abs(dynamics::constraint_values(d.model, sample.q)[0]));
    peak_force = std::max(peak_force, std::abs(lambda_hand[k][0]));
  }
  std::printf(
      "sliding body, YAML vs by hand: max |dq| %.2e, max |d lambda| %.2e N of %.1f N, "
      "max |height of P| %.2e m\n",
      worst_q, worst_lambda, peak_force, worst_height);
  // Each step converges to Newton increments of 1e-12 (relative); the padded system's Newton
  // matrix is factorised with other pivots, so the two converged points differ at that level
  // and the differences add up over the 800 steps (the unconstrained double pendulum above agrees
  // bit for bit). A multiplier reacts to a constraint rounding eps with about 4 m eps / dt^2.
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_lambda, 1e-8 * peak_force);
  EXPECT_LT(worst_height, 1e-12);
}

TEST_F(ForwardCompile, BallOnFloorSurfaceContactIsItsCentreOnAPlane) {
  // Engin-type contact from YAML (a spherical cap on a body whose origin is not its mass centre,
  // on the polynomial plane h = 0 of ground) against the closed form: the ball's centre moves on
  // the plane y = r, a point_on_plane constraint of the same body (tests/dynamics do this with
  // models built by hand).
  const std::string body =
      "format: jointload-model-1\nname: ball\ngravity_m_s2: [0, -9.81, 0]\n"
      "bodies:\n  ball: {mass_kg: 1.2, mass_centre_m: [0.01, -0.03, 0.02], "
      "inertia_kg_m2: [0.02, 0.005, 0.018]}\n"
      "points:\n  centre: {body: ball, at_m: [0, 0, 0]}\n"
      "joints:\n  free:\n    type: free\n    parent: ground\n    child: ball\n"
      "    sequence: BodyXYZ\n    initial: {position_m: [0.1, 0.1, -0.05], angles_rad: [0.3, "
      "-0.2, 0.5], velocity_m_s: [0.4, 0, -0.2], rates_rad_s: [0, 0.3, 0]}\n"
      "simulation: {dt_s: 0.001, duration_s: 0.4, increment_tolerance: 1e-12}\n";
  ForwardDescription contact = compile_forward_model(
      write(body + "constraints:\n  - name: on_floor\n    type: surface_contact\n"
                   "    surface_a: {body: ground, coefficients_m: [0], outward: 1}\n"
                   "    surface_b: {body: ball, sphere: {centre_m: [0, 0, 0], radius_m: 0.1}, "
                   "outward: -1}\n",
            "contact.yaml"));
  ASSERT_EQ(contact.model.algebraic_count(), 5);
  ForwardDescription plane = compile_forward_model(write(
      body + "constraints:\n  - {name: on_floor, type: point_on_plane, point: centre, normal: "
             "[0, 1, 0], through_m: [0, 0.1, 0]}\n",
      "plane.yaml"));
  // The free joint moves the ball's origin (its centre, child_at_m 0): it starts at height r
  // with no normal velocity (the point_on_plane model's start check confirms it).
  const dynamics::Simulation a = simulated(contact), b = simulated(plane);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double worst_q = 0.0, worst_force = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    worst_q = std::max(worst_q, (a.samples[k].q - b.samples[k].q).cwiseAbs().maxCoeff());
    worst_force =
        std::max(worst_force, std::abs(a.samples[k].algebraic[0] - b.samples[k].algebraic[0]));
    peak = std::max(peak, std::abs(b.samples[k].algebraic[0]));
  }
  std::printf(
      "ball on floor, surface_contact vs point_on_plane: max |dq| %.2e, max |d force| "
      "%.2e N of %.2f N\n",
      worst_q, worst_force, peak);
  EXPECT_LT(worst_q, 1e-9);
  EXPECT_LT(worst_force, 1e-6 * peak);
  // A pose that lifts the ball off the floor is refused at the constraint.
  const std::string lifted =
      error_of(replaced(body, "position_m: [0.1, 0.1, -0.05]", "position_m: [0.1, 0.2, -0.05]") +
               "constraints:\n  - name: on_floor\n    type: surface_contact\n"
               "    surface_a: {body: ground, coefficients_m: [0], outward: 1}\n"
               "    surface_b: {body: ball, sphere: {centre_m: [0, 0, 0], radius_m: 0.1}, "
               "outward: -1}\n");
  EXPECT_NE(lifted.find("'constraints[0]': the initial pose does not put the surfaces in contact"),
            std::string::npos)
      << lifted;
}

TEST_F(ForwardCompile, PolynomialSurfaceIsTakenFromTheBodysOrigin) {
  // f(u, v) = c + a u + b v + A u^2 + C u v + B v^2 on a body whose mass centre is off its origin
  // (the engine's surfaces are from the mass centre: the compiler re-expands the polynomial).
  // With the body unrotated and its origin at height -f_min, its lowest point touches the ground
  // plane there, at (u*, v*) where the gradient vanishes.
  const double c = 0.02, a = 0.3, bv = -0.2, A = 2.0, C = 0.5, B = 3.0;
  Eigen::Matrix2d hessian;
  hessian << 2 * A, C, C, 2 * B;
  const Eigen::Vector2d low = hessian.lu().solve(Eigen::Vector2d(-a, -bv));
  const double f_min = c + a * low[0] + bv * low[1] + A * low[0] * low[0] + C * low[0] * low[1] +
                       B * low[1] * low[1];
  const Eigen::Vector3d mass_centre(0.03, 0.05, -0.04);
  // Table order a00, a01, a02, a10, a11, a20 (p the power of u, q of v).
  const std::string yaml =
      "format: jointload-model-1\nname: bowl\ngravity_m_s2: [0, -9.81, 0]\n"
      "bodies:\n  shell: {mass_kg: 1, mass_centre_m: " +
      vec(mass_centre) +
      ", inertia_kg_m2: [0.01, 0.01, 0.01]}\n"
      "joints:\n  free: {type: free, parent: ground, child: shell, sequence: BodyXYZ, "
      "initial: {position_m: [0, " +
      number(-f_min) +
      ", 0]}}\nconstraints:\n  - name: on_floor\n    type: surface_contact\n"
      "    surface_a: {body: ground, coefficients_m: [0], outward: 1}\n"
      "    surface_b: {body: shell, outward: -1, coefficients_m: [" +
      number(c) + ", " + number(bv) + ", " + number(B) + ", " + number(a) + ", " + number(C) +
      ", " + number(A) + "]}\n";
  const ForwardDescription d = compile_forward_model(write(yaml));
  ASSERT_EQ(d.algebraic0.size(), 5);
  // (u_a, v_a) on the floor in ground axes = the origin-frame (u*, v*); (u_b, v_b) from G.
  EXPECT_NEAR(d.algebraic0[1], low[0], 1e-12);
  EXPECT_NEAR(d.algebraic0[2], low[1], 1e-12);
  EXPECT_NEAR(d.algebraic0[3], low[0] - mass_centre.x(), 1e-12);
  EXPECT_NEAR(d.algebraic0[4], low[1] - mass_centre.z(), 1e-12);
  // One metre higher it does not touch.
  const std::string off = error_of(replaced(yaml, "position_m: [0, ", "position_m: [0, 1 + "));
  EXPECT_NE(off.find("does not put the surfaces in contact"), std::string::npos) << off;
}

TEST_F(ForwardCompile, AppliedPulseWorkBalancesTheEnergyChange) {
  std::string yaml = pendulum_yaml(0.8, 1.5, 0, 1e-3, 1.0);
  yaml +=
      "points:\n  tip: {body: rod, at_m: [0, -0.8, 0]}\n"
      "applied_loads:\n"
      "  - {name: push, force: rod, at: tip, pulse: {shape: haversine, start_s: 0.1, "
      "duration_s: 0.2, peak_N: [3, 0, 0]}}\n"
      "  - {name: twist, torque: rod, axes: body, value_Nm: [0, 0, -0.2]}\n";
  const dynamics::Simulation s = simulated(compile_forward_model(write(yaml)));
  ASSERT_TRUE(s.ok());
  const double worst = worst_balance_J(s);
  double peak_work = 0.0;
  for (const auto& sample : s.samples) peak_work = std::max(peak_work, std::abs(sample.work_J));
  std::printf("pulse on a pendulum: work up to %.4f J, energy balance within %.2e J\n", peak_work,
              worst);
  EXPECT_GT(peak_work, 0.05);
  EXPECT_LT(worst, 1e-4 * peak_work);
}

// A pendulum held by two bundles from ground to its tip, the inverse side's `ligaments:` map:
// L0 = L(initial pose) / ratio, so both start taut (ratio > 1) and the swing is conservative.
std::string ligament_pendulum_yaml(double dt) {
  return pendulum_yaml(0.8, 1.5, 20, dt, 2.0) +
         "ligaments:\n  bundles:\n"
         "    front: {ground_m: [0.3, -0.9, 0], rod_m: [0, -0.8, 0], k_N: 2000, ratio: 1.02}\n"
         "    back: {ground_m: [-0.3, -0.9, 0], rod_m: [0, -0.8, 0], k_N: 2000, ratio: 1.02}\n"
         "  attachments: {ground_m: ground, rod_m: rod}\n"
         "  law: quadratic\n  stiffness: k_N\n  reference_length_ratio: ratio\n";
}

TEST_F(ForwardCompile, LigamentBundlesUseTheInverseSidesLawsAndStoreEnergy) {
  const ForwardDescription d = compile_forward_model(write(ligament_pendulum_yaml(1e-3)));
  ASSERT_EQ(d.model.ligaments().size(), 2u);
  const double angle = 20.0 * M_PI / 180.0;
  const Eigen::Vector3d tip(0.8 * std::sin(angle), -0.8 * std::cos(angle), 0.0);
  const double front_length = (tip - Eigen::Vector3d(0.3, -0.9, 0)).norm();
  EXPECT_NEAR(d.model.ligaments()[0].law.reference_length_m, front_length / 1.02, 1e-15);
  EXPECT_EQ(d.model.ligaments()[0].law.kind, forces::LigamentLawKind::kOuttenQuadratic);
  // The energy error is the trapezoidal rule's truncation error on a nonlinear system: second
  // order in dt, and small against the energy the bundles store.
  double worst[2] = {0.0, 0.0}, peak_elastic = 0.0;
  for (int level = 0; level < 2; ++level) {
    const dynamics::Simulation s = simulated(compile_forward_model(
        write(ligament_pendulum_yaml(level == 0 ? 1e-3 : 5e-4), "level.yaml")));
    ASSERT_TRUE(s.ok());
    worst[level] = worst_balance_J(s);
    for (const auto& sample : s.samples)
      peak_elastic = std::max(peak_elastic, sample.energy.elastic);
  }
  std::printf(
      "pendulum on two quadratic bundles: elastic energy up to %.4f J, energy balance "
      "%.2e J at dt 1 ms, %.2e J at 0.5 ms\n",
      peak_elastic, worst[0], worst[1]);
  EXPECT_GT(peak_elastic, 0.01);
  EXPECT_LT(worst[0], 1e-3 * peak_elastic);
  EXPECT_NEAR(worst[0] / worst[1], 4.0, 0.4);
}

const char* kGood =
    "format: jointload-model-1\nname: two\n"
    "bodies:\n  upper: {mass_kg: 1, inertia_kg_m2: [0.1, 0.1, 0.1]}\n"
    "  lower: {mass_kg: 1, inertia_kg_m2: [0.1, 0.1, 0.1]}\n"
    "joints:\n"
    "  shoulder: {type: revolute, parent: ground, child: upper, axis: [0, 0, 1]}\n"
    "  elbow: {type: revolute, parent: upper, child: lower, parent_at_m: [0, -1, 0], "
    "axis: [0, 0, 1]}\n";

TEST_F(ForwardCompile, BadInputIsOneLineNamingFileLineAndKey) {
  EXPECT_EQ(error_of(kGood), "");
  const std::string unknown = error_of(replaced(kGood, "child: lower", "chlid: lower"));
  EXPECT_NE(unknown.find("model.yaml:8: 'joints.elbow.child': missing (is 'chlid' a misspelling"),
            std::string::npos)
      << unknown;
  const std::string typo = error_of(replaced(kGood, "parent_at_m", "parent_at"));
  EXPECT_NE(typo.find("unknown key (did you mean 'parent_at_m'?)"), std::string::npos) << typo;
  const std::string order = error_of(
      "format: jointload-model-1\nname: two\n"
      "bodies:\n  upper: {mass_kg: 1, inertia_kg_m2: [0.1, 0.1, 0.1]}\n"
      "  lower: {mass_kg: 1, inertia_kg_m2: [0.1, 0.1, 0.1]}\n"
      "joints:\n"
      "  elbow: {type: revolute, parent: upper, child: lower, axis: [0, 0, 1]}\n"
      "  shoulder: {type: revolute, parent: ground, child: upper, axis: [0, 0, 1]}\n");
  EXPECT_NE(order.find("model.yaml:7: 'joints.elbow.parent': body 'upper' has no joint yet"),
            std::string::npos)
      << order;
  const std::string missing =
      error_of(replaced(kGood, ", axis: [0, 0, 1]}\n  elbow", "}\n  elbow"));
  EXPECT_NE(missing.find("'joints.shoulder.axis'"), std::string::npos) << missing;
  const std::string unjointed = error_of(
      replaced(kGood,
               "  elbow: {type: revolute, parent: upper, child: lower, parent_at_m: [0, -1, 0], "
               "axis: [0, 0, 1]}\n",
               ""));
  EXPECT_NE(unjointed.find("body 'lower' has no joint"), std::string::npos) << unjointed;
  const std::string body = error_of(replaced(kGood, "child: lower", "child: lowr"));
  EXPECT_NE(body.find("no body 'lowr' (did you mean 'lower'?)"), std::string::npos) << body;
  const std::string kind =
      error_of(replaced(kGood, "type: revolute, parent: upper", "type: hinge, parent: upper"));
  EXPECT_NE(kind.find("'joints.elbow.type'"), std::string::npos) << kind;
  const std::string off_plane =
      error_of(std::string(kGood) +
               "points:\n  tip: {body: lower, at_m: [0, -1, 0]}\n"
               "constraints:\n  - {name: floor, type: point_on_plane, point: tip, "
               "normal: [0, 1, 0], through_m: [0, -1.5, 0]}\n");
  EXPECT_NE(
      off_plane.find("'constraints[0]': the initial coordinates violate the constraint by -0.5 m"),
      std::string::npos)
      << off_plane;
  const std::string both_units =
      error_of(replaced(kGood, "axis: [0, 0, 1]}\n  elbow",
                        "axis: [0, 0, 1], initial: {angle_deg: 1, angle_rad: 1}}\n  elbow"));
  EXPECT_NE(both_units.find("give one of 'angle_deg' and 'angle_rad'"), std::string::npos)
      << both_units;
  for (const std::string& e : {unknown, typo, order, missing, unjointed, body, kind, off_plane})
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST_F(ForwardCompile, OneFileServesTheInverseAndTheForwardSide) {
  // The inverse compiler accepts the forward sections (and the forward one the inverse sections):
  // the bundled two-link arm carries both.
  const std::string arm = kSource + "/data/models/two_link_arm.yaml";
  const ForwardDescription d = compile_forward_model(arm);
  EXPECT_EQ(d.model.body_count(), 2);
  EXPECT_EQ(d.model.coordinate_count(), 2);
  EXPECT_TRUE(simulated(d).ok());
}

}  // namespace
}  // namespace jointload::model
