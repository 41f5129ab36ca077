// Engin's 3-D knee on the engine (lowerlimb/forward_knee3d_*): the planar limit against the 2-D
// model, energy balance over the report's sweep, second-order convergence, the start pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lowerlimb/forward_knee3d_case.hpp"
#include "lowerlimb/forward_knee3d_run.hpp"
#include "lowerlimb/forward_run.hpp"

namespace jointload::lowerlimb {
namespace {

constexpr double kHalfWidth = 0.02;  // z of the two mirrored contacts and ligament halves [m]

ForwardCase two_d_case() {
  ForwardCase c =
      read_forward_case(std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward/default_case.yaml");
  c.newton.increment_tolerance = 1e-12;  // both models to rounding: the test compares them
  c.hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();
  return c;
}

// The planar limit of the 3-D model, built from the 2-D model's data:
//  - femoral surfaces (both) y = f1(x), independent of z (a cylinder along z);
//  - tibial surfaces y' = f2(x') + c (z' -+ d)^2 with c = -20 /m (two ridges along x' at
//    z' = +-d, convex toward the femur). On the plane z' = +-d their value and slopes are the 2-D
//    profile's and d/dz' = 0, so the contacts stay there and the contact equations reduce to the
//    2-D ones; the ridge only pins where the contact line is touched;
//  - every 2-D spring becomes two bundles at z = +d and z = -d on both bones, each with half the
//    2-D stiffness (k (L - l)^2 / 2 each, the same L and l): their sum is the 2-D spring;
//  - Izz = the 2-D Iz (the others do not enter a planar motion), the pulse along -x' through the
//    centre of mass; flexion = a1 - 180 deg (the 2-D alpha is a1).
// By symmetry each contact carries half of the 2-D contact force.
Knee3dCase planar_limit(const ForwardCase& two_d) {
  const ForwardKneeModel& m = two_d.model;
  Knee3dCase c;
  c.source = "planar limit";
  Knee3dModel& k = c.model;
  for (int side = 0; side < kCondyleCount; ++side) {
    const double d = side == kMedial ? kHalfWidth : -kHalfWidth;
    forces::PolynomialSurface femur;
    femur.degree = m.femur_profile.degree;
    for (int p = 0; p <= femur.degree; ++p) femur.a[p][0] = m.femur_profile.c[p];
    femur.outward = 1.0;
    forces::PolynomialSurface tibia;
    tibia.degree = std::max(2, m.tibia_profile.degree);
    for (int p = 0; p <= m.tibia_profile.degree; ++p) tibia.a[p][0] = m.tibia_profile.c[p];
    const double curvature = -20.0;
    tibia.a[0][0] += curvature * d * d;
    tibia.a[0][1] += -2.0 * curvature * d;
    tibia.a[0][2] += curvature;
    tibia.outward = 1.0;
    k.femur_surfaces[side] = femur;
    k.tibia_surfaces[side] = tibia;
    for (int j = 0; j < kLigamentCount; ++j) {
      const LigamentSpring& s = m.ligaments[j];
      Knee3dLigament b;
      b.name = std::string(kLigamentNames[j]) + (side == kMedial ? "_plus" : "_minus");
      b.femur_origin = Eigen::Vector3d(s.femur_origin.x(), s.femur_origin.y(), d);
      b.tibia_insertion = Eigen::Vector3d(s.tibia_insertion.x(), s.tibia_insertion.y(), d);
      b.law = forces::engin_law(0.5 * s.stiffness_N_per_m2, 1.0);
      k.ligaments.push_back(b);
    }
  }
  k.tibia_mass_kg = m.tibia_mass_kg;
  k.tibia_inertia_kgm2 = Eigen::Vector3d(0.05, 0.004, m.tibia_inertia_kgm2).asDiagonal();
  k.flexion_sign = 1.0;
  k.flexion_zero_rad = M_PI;
  const KneePose start = initial_pose(m, two_d.initial_xc_m, two_d.initial_xpc_m);
  c.start.flexion_deg = start.flexion_deg();
  c.start.tibia_contact_x_m = start.xpc;
  c.start_guess.q << start.x0 + 1e-3, start.y0 - 1e-3, 0.0, start.alpha, 0.0, 0.0;
  c.start_guess.patch[kMedial] = Eigen::Vector4d(start.xc, kHalfWidth, start.xpc, kHalfWidth);
  c.start_guess.patch[kLateral] = Eigen::Vector4d(start.xc, -kHalfWidth, start.xpc, -kHalfWidth);
  c.reference_pose = c.start_guess;
  c.ligament_reference = LigamentReference::StartPose;
  c.pulse.shape = two_d.pulse;
  c.pulse.force_N = Eigen::Vector3d(-two_d.pulse.amplitude_N, 0.0, 0.0);
  c.dt_s = two_d.dt_s;
  c.newton = two_d.newton;
  c.stop_rule = two_d.stop_rule;
  c.turning_point_after_s = two_d.turning_point_after_s;
  c.end_time_s = two_d.end_time_s;
  return c;
}

double column_max_abs(const NumericTable& t, const std::string& name) {
  double m = 0.0;
  for (double v : t.column(name)) m = std::max(m, std::abs(v));
  return m;
}

TEST(ForwardKnee3dPlanarLimit, StartPoseIsTheTwoDModels) {
  const ForwardCase two_d = two_d_case();
  const Knee3dCase c = planar_limit(two_d);
  const Knee3dPose p = solve_contact_pose(c.model, c.start, c.start_guess, "planar limit");
  const KneePose start = initial_pose(two_d.model, two_d.initial_xc_m, two_d.initial_xpc_m);
  EXPECT_NEAR(p.q[0], start.x0, 1e-12);
  EXPECT_NEAR(p.q[1], start.y0, 1e-12);
  EXPECT_NEAR(p.q[3], start.alpha, 1e-12);
  EXPECT_NEAR(p.q[4], 0.0, 1e-12);
  for (int side = 0; side < kCondyleCount; ++side) {
    EXPECT_NEAR(p.patch[side][0], start.xc, 1e-12);
    EXPECT_NEAR(p.patch[side][2], start.xpc, 1e-12);
    EXPECT_NEAR(std::abs(p.patch[side][3]), kHalfWidth, 1e-12);
  }
}

// Motion and contact force of the 3-D model equal the 2-D model's to 1e-6 relative, row by row to
// the turning point, for a rectangular and a decaying-sine pulse, with the report's Newmark rule
// and with generalized-alpha (rho_inf = 0.8) in both models. Each mirrored contact carries half:
// with generalized-alpha to 1e-6 as well; with Newmark the split drifts by up to ~1e-3 of the
// peak (printed), because the trapezoidal rule leaves the period-2-steps mode of the index-3
// multipliers undamped (README, dynamics/) and the antisymmetric (varus) combination of the two
// forces is such a mode, fed by rounding; their sum, the 2-D force, is not affected.
TEST(ForwardKnee3dPlanarLimit, MotionAndContactForceEqualTheTwoDModel) {
  for (const bool damped : {false, true})
    for (const PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine}) {
      ForwardCase two_d = two_d_case();
      two_d.pulse.shape = shape;
      two_d.pulse.amplitude_N = shape == PulseShape::Rectangular ? 20.0 : 100.0;
      two_d.pulse.duration_s = shape == PulseShape::Rectangular ? 0.15 : 0.10;
      if (damped) two_d.newton = numerics::generalized_alpha(0.8, two_d.newton);
      const ForwardRun planar = run_forward(two_d);
      const Knee3dRun spatial = run_forward3d(planar_limit(two_d));
      ASSERT_TRUE(planar.ok()) << planar.message;
      ASSERT_TRUE(spatial.ok()) << spatial.message;
      ASSERT_EQ(planar.summary.stop, ForwardStop::TurningPoint);
      ASSERT_EQ(spatial.summary.stop, ForwardStop::TurningPoint);
      EXPECT_EQ(spatial.summary.turning_time_s, planar.summary.turning_time_s);
      ASSERT_EQ(spatial.table.rows.size(), planar.table.rows.size());
      const auto& p = planar.table;
      const auto& s = spatial.table;
      const std::vector<std::pair<std::string, std::string>> pairs = {
          {"flexion_deg", "flexion_deg"}, {"x0_m", "tibia_x_m"}, {"y0_m", "tibia_y_m"}};
      double motion = 0.0;
      for (const auto& [a, b] : pairs) {
        const std::vector<double> va = p.column(a), vb = s.column(b);
        const double scale = column_max_abs(p, a);
        for (std::size_t i = 0; i < va.size(); ++i)
          motion = std::max(motion, std::abs(va[i] - vb[i]) / scale);
      }
      const std::vector<double> n = p.column("contact_N"), nm = s.column("medial_contact_N"),
                                nl = s.column("lateral_contact_N");
      const double n_scale = column_max_abs(p, "contact_N");
      double total = 0.0, split = 0.0, total_filtered = 0.0;
      std::vector<double> difference(n.size());
      for (std::size_t i = 0; i < n.size(); ++i) {
        difference[i] = n[i] - (nm[i] + nl[i]);
        total = std::max(total, std::abs(difference[i]) / n_scale);
        split = std::max(split, std::abs(nm[i] - nl[i]) / n_scale);
      }
      // The same difference with the period-2-steps mode filtered out ((d_i-1 + 2 d_i + d_i+1)/4
      // has a zero at that frequency).
      for (std::size_t i = 1; i + 1 < n.size(); ++i)
        total_filtered = std::max(
            total_filtered,
            std::abs(0.25 * (difference[i - 1] + 2.0 * difference[i] + difference[i + 1])) /
                n_scale);
      std::printf(
          "planar limit (%s, %s): motion %.3g, contact force %.3g (period-2 mode "
          "filtered %.3g), medial-lateral split %.3g (relative to the peak) over %zu rows, "
          "turning %.4f s\n",
          pulse_shape_name(shape), damped ? "generalized-alpha 0.8" : "Newmark", motion, total,
          total_filtered, split, n.size(), spatial.summary.turning_time_s);
      EXPECT_LT(motion, 1e-6);
      EXPECT_LT(total_filtered, 1e-6);
      if (damped) {
        EXPECT_LT(total, 1e-6);
        EXPECT_LT(split, 1e-6);
      }
      // Out of the plane nothing moves.
      EXPECT_LT(column_max_abs(s, "tibia_z_m"), 1e-9);
      EXPECT_LT(column_max_abs(s, "varus_deg"), 1e-7);
      EXPECT_LT(column_max_abs(s, "internal_rotation_deg"), 1e-7);
    }
}

// Every pulse of the report's sweep (rect and sine, 20-180 N, 0.05-0.15 s) on the planar limit:
// the 3-D energy balance (kinetic + elastic - work of the pulse) stays under 0.1 % of the work.
TEST(ForwardKnee3dEnergy, BalanceOverTheReportsSweepInThePlanarLimit) {
  double worst = 0.0;
  for (const PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (const double amplitude : {20.0, 60.0, 100.0, 140.0, 180.0})
      for (const double duration : {0.05, 0.10, 0.15}) {
        ForwardCase two_d = two_d_case();
        two_d.newton.increment_tolerance = 1e-4;  // the report's tolerance
        two_d.pulse.shape = shape;
        two_d.pulse.amplitude_N = amplitude;
        two_d.pulse.duration_s = duration;
        const Knee3dRun r = run_forward3d(planar_limit(two_d));
        ASSERT_TRUE(r.ok()) << r.message;
        EXPECT_LT(r.summary.max_drift_pct, 0.1)
            << pulse_shape_name(shape) << " " << amplitude << " N " << duration << " s";
        worst = std::max(worst, r.summary.max_drift_pct);
      }
  std::printf("planar-limit sweep: worst energy balance %.3g %% of the work\n", worst);
}

Knee3dCase engin_default() {
  return read_forward3d_case(std::string(JOINTLOAD_SOURCE_DIR) +
                             "/data/forward3d/default_case.yaml");
}

TEST(ForwardKnee3dEngin, DefaultCaseRunsWithBothContactsAndBalancesEnergy) {
  const Knee3dCase c = engin_default();
  const Knee3dRun r = run_forward3d(c);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.summary.max_drift_pct, 0.1);
  EXPECT_LT(r.summary.max_constraint_residual_m, 1e-12);
  // Both condyles carry load (a two-contact solution, not one contact doing the work).
  EXPECT_GT(r.summary.peak_contact_N[kMedial], 1.0);
  EXPECT_GT(r.summary.peak_contact_N[kLateral], 1.0);
  std::printf(
      "Engin 3-D default: stop %s at %.4f s, flexion %.2f -> %.2f deg, peak medial %.1f N, "
      "lateral %.1f N, drift %.3g %%\n",
      stop_name(r.summary.stop), r.summary.end_time_s, r.summary.start.flexion_deg,
      r.summary.min_flexion_deg, r.summary.peak_contact_N[kMedial],
      r.summary.peak_contact_N[kLateral], r.summary.max_drift_pct);
}

// Every pulse of the report's sweep on Engin's 3-D knee (the default start, 0.5 s at most): each
// run balances energy within 0.1 % on every row it computed; where it stops early the message
// says why (printed for the note).
TEST(ForwardKnee3dEngin, EveryPulseOfTheSweepBalancesEnergy) {
  double worst = 0.0;
  for (const PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (const double amplitude : {20.0, 60.0, 100.0, 140.0, 180.0})
      for (const double duration : {0.05, 0.10, 0.15}) {
        Knee3dCase c = engin_default();
        c.pulse.shape.shape = shape;
        c.pulse.shape.duration_s = duration;
        c.pulse.force_N = Eigen::Vector3d(-amplitude, 0.0, 0.0);
        c.stop_rule = StopRule::TurningPoint;
        c.end_time_s = 0.5;
        const Knee3dRun r = run_forward3d(c);
        ASSERT_GT(r.table.rows.size(), 100u) << r.message;
        EXPECT_LT(r.summary.max_drift_pct, 0.1);
        worst = std::max(worst, r.summary.max_drift_pct);
        std::printf(
            "sweep %s %5.0f N %.2f s: %s at %.4f s, flexion min %.2f deg, peak medial %.1f "
            "N lateral %.1f N, drift %.2g %%\n",
            pulse_shape_name(shape), amplitude, duration, stop_name(r.summary.stop),
            r.summary.end_time_s, r.summary.min_flexion_deg, r.summary.peak_contact_N[kMedial],
            r.summary.peak_contact_N[kLateral], r.summary.max_drift_pct);
      }
  std::printf("Engin 3-D sweep: worst energy balance %.3g %%\n", worst);
}

// Halving dt: the state at a fixed time converges at second order (successive differences shrink
// about 4-fold) on Engin's 3-D knee with the smooth decaying-sine pulse.
TEST(ForwardKnee3dEngin, HalvingTheStepIsSecondOrder) {
  Knee3dCase c = engin_default();
  c.pulse.shape.shape = PulseShape::DecayingSine;
  c.stop_rule = StopRule::EndTime;
  c.end_time_s = 0.08;
  c.newton.increment_tolerance = 1e-12;
  std::vector<Eigen::VectorXd> ends;
  for (const double dt : {4e-4, 2e-4, 1e-4, 5e-5}) {
    c.dt_s = dt;
    const Knee3dRun r = run_forward3d(c);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto& last = r.table.rows.back();
    ASSERT_NEAR(last[0], c.end_time_s, 1e-12);
    Eigen::VectorXd v(6);
    for (int i = 0; i < 6; ++i) v[i] = last[1 + i] * (i < 3 ? 1.0 : M_PI / 180.0);
    ends.push_back(v);
  }
  const double d1 = (ends[0] - ends[1]).norm(), d2 = (ends[1] - ends[2]).norm(),
               d3 = (ends[2] - ends[3]).norm();
  std::printf("Engin 3-D dt halving: differences %.3g %.3g %.3g, ratios %.3f %.3f\n", d1, d2, d3,
              d1 / d2, d2 / d3);
  EXPECT_NEAR(d1 / d2, 4.0, 0.4);
  EXPECT_NEAR(d2 / d3, 4.0, 0.4);
}

}  // namespace
}  // namespace jointload::lowerlimb

namespace jointload::lowerlimb {
namespace {

// Unilateral contact in the planar limit against the 2-D model's separating contact (plastic
// impact, lowerlimb/forward_impact.hpp): on the default pulse both mirrored condyles lift off
// where the 2-D contact does, the tibia flies, and both re-contact with the same plastic impact
// (same time and energy lost); the turning point follows.
TEST(ForwardKnee3dUnilateral, PlanarLimitSeparatesAndRecontactsAsTheTwoDModel) {
  ForwardCase two_d = two_d_case();
  two_d.unilateral_contact = true;
  two_d.separation = true;
  // Generalized-alpha (as the 2-D README advises with separation): the trapezoidal rule's
  // undamped multiplier mode is excited by the shortened event steps.
  two_d.newton = numerics::generalized_alpha(0.8, two_d.newton);
  const ForwardRun planar = run_forward(two_d);
  ASSERT_TRUE(planar.ok()) << planar.message;
  ASSERT_GE(planar.impacts.size(), 1u);
  Knee3dCase c = planar_limit(two_d);
  c.unilateral_contact = true;
  const Knee3dRun spatial = run_forward3d(c);
  ASSERT_TRUE(spatial.ok()) << spatial.message;
  for (const Knee3dEvent& e : spatial.events)
    std::printf("3-D event: %s %s at %.6f s, approach %.4g m/s, lost %.4g J\n", e.condyle.c_str(),
                e.kind.c_str(), e.t_s, e.approach_m_per_s, e.energy_lost_J);
  for (const ImpactRecord& i : planar.impacts)
    std::printf("2-D impact at %.6f s, approach %.4g m/s, lost %.4g J\n", i.t_s,
                i.approach_speed_m_per_s, i.energy_lost_J);
  std::printf("turning: 3-D %.5f s, 2-D %.5f s; lost 3-D %.4g J, 2-D %.4g J; drift %.3g %%\n",
              spatial.summary.turning_time_s, planar.summary.turning_time_s,
              spatial.summary.energy_lost_J, planar.summary.energy_lost_J,
              spatial.summary.max_drift_pct);
  EXPECT_EQ(spatial.summary.impacts > 0, true);
  EXPECT_NEAR(spatial.summary.energy_lost_J, planar.summary.energy_lost_J,
              1e-3 * planar.summary.energy_lost_J);
  EXPECT_NEAR(spatial.summary.turning_time_s, planar.summary.turning_time_s, 2e-4);
  // Energy: internal + lost - work at the end under 0.1 % of the work (the largest relative
  // value, 1.2 %, is generalized-alpha's first step, as in the 2-D model: README).
  const std::vector<double> balance = spatial.table.column("energy_balance_J"),
                            work = spatial.table.column("work_J");
  std::printf("final energy balance %.3g %% of the work\n", 100.0 * balance.back() / work.back());
  EXPECT_LT(std::abs(balance.back()), 1e-3 * work.back());
}

// The bundled lift-off case (data/forward3d/lift_off_case.yaml): a varus torque pulse on Engin's
// 3-D knee lifts the lateral condyle off; the medial condyle carries the load alone, the lateral
// gap stays open (>= 0) and the energy balance holds.
TEST(ForwardKnee3dUnilateral, VarusTorqueLiftsTheLateralCondyleOff) {
  const Knee3dCase c =
      read_forward3d_case(std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward3d/lift_off_case.yaml");
  ASSERT_TRUE(c.unilateral_contact);
  const Knee3dRun r = run_forward3d(c);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GE(r.events.size(), 1u);
  EXPECT_EQ(r.events.front().condyle, "lateral");
  EXPECT_EQ(r.events.front().kind, "lift_off");
  EXPECT_EQ(r.summary.peak_contact_N[kLateral], 0.0);
  EXPECT_GT(r.summary.peak_contact_N[kMedial], 5.0);
  EXPECT_GE(r.summary.min_contact_N[kMedial], 0.0);
  for (const double gap : r.table.column("lateral_gap_m")) EXPECT_GE(gap, 0.0);
  const std::vector<double> balance = r.table.column("energy_balance_J"),
                            work = r.table.column("work_J");
  EXPECT_LT(std::abs(balance.back()), 1e-3 * work.back());
  std::printf(
      "lift-off case: lateral lifts off at %.4f s, max gap %.3g mm, peak medial %.1f N, "
      "final balance %.3g %% of the work\n",
      r.events.front().t_s, 1e3 * r.summary.max_gap_m, r.summary.peak_contact_N[kMedial],
      100.0 * balance.back() / work.back());
}

}  // namespace
}  // namespace jointload::lowerlimb
