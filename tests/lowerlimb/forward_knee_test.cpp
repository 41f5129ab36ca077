// Forward knee model: start pose, residual and its Jacobian, case files
// (lowerlimb/forward_knee_model.hpp, forward_knee_dynamics.hpp, forward_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/forward_knee_dynamics.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {
namespace {

std::string bundled_case() {
  return std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward/default_case.yaml";
}

double rounded(double value, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(value * scale) / scale;
}

TEST(ForwardKneePose, ReproducesTheReportsStartToThePrintedDigits) {
  const ForwardCase c = read_forward_case(bundled_case());
  const KneePose pose = initial_pose(c.model, c.initial_xc_m, c.initial_xpc_m);
  // Report p. 108: x0 = -20.16 cm, y0 = 17.49 cm, alpha = 234.79 deg (flexion 54.79 deg).
  EXPECT_DOUBLE_EQ(rounded(pose.x0 * 100.0, 2), -20.16);
  EXPECT_DOUBLE_EQ(rounded(pose.y0 * 100.0, 2), 17.49);
  EXPECT_DOUBLE_EQ(rounded(pose.alpha * 180.0 / M_PI, 2), 234.79);
  EXPECT_DOUBLE_EQ(rounded(pose.flexion_deg(), 2), 54.79);
}

TEST(ForwardKneePose, PrintedEquation87CoefficientMissesThePublishedStart) {
  ForwardCase c = read_forward_case(bundled_case());
  EXPECT_DOUBLE_EQ(c.model.tibia_profile.c[2], kTibiaX2CoefficientListing);
  c.model.tibia_profile.c[2] = kTibiaX2CoefficientPrinted;
  const KneePose pose = initial_pose(c.model, c.initial_xc_m, c.initial_xpc_m);
  EXPECT_DOUBLE_EQ(rounded(pose.x0 * 100.0, 2), -20.17);
  EXPECT_DOUBLE_EQ(rounded(pose.y0 * 100.0, 2), 17.47);
  EXPECT_DOUBLE_EQ(rounded(pose.alpha * 180.0 / M_PI, 2), 234.86);
}

TEST(ForwardKneePose, StartSatisfiesCompatibilityAndColinearity) {
  ForwardCase c = read_forward_case(bundled_case());
  const KneePose pose = initial_pose(c.model, c.initial_xc_m, c.initial_xpc_m);
  set_slack_lengths(c.model, pose);
  const KneeContactSystem system{&c.model, &c.pulse};
  const Eigen::Vector3d q(pose.x0, pose.y0, pose.alpha), zero = Eigen::Vector3d::Zero();
  const Eigen::Vector3d lambda(pose.xc, pose.xpc, 0.0);
  Eigen::Matrix<double, 6, 1> r;
  system.residual(q, zero, zero, lambda, 0.0, r);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-14);  // at rest, unloaded, slack springs: all rows vanish
  for (const auto& spring : c.model.ligaments) EXPECT_EQ(ligament_tension(spring, pose), 0.0);
}

TEST(ForwardKneeDynamics, JacobianMatchesCentralDifferences) {
  ForwardCase c = read_forward_case(bundled_case());
  const KneePose pose = initial_pose(c.model, c.initial_xc_m, c.initial_xpc_m);
  set_slack_lengths(c.model, pose);
  c.pulse.shape = PulseShape::DecayingSine;
  c.pulse.amplitude_N = 100.0;
  c.pulse.duration_s = 0.1;
  c.pulse.moment_Nm = 2.0;
  const KneeContactSystem system{&c.model, &c.pulse};
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    numerics::NewmarkState<3, 3> from;
    from.t = 0.02;
    // Off the start so that every spring is stretched and every term is live.
    from.q << pose.x0 + 0.004 + 0.001 * jitter(random), pose.y0 + 0.006 + 0.001 * jitter(random),
        pose.alpha - 0.2 + 0.05 * jitter(random);
    from.qd << 0.1 * jitter(random), 0.2 * jitter(random), -3.0 + jitter(random);
    from.qdd << jitter(random), jitter(random), 10.0 * jitter(random);
    from.lambda << pose.xc + 0.002 * jitter(random), pose.xpc + 0.002 * jitter(random), 50.0;
    int stretched = 0;
    const KneePose probe{from.q[0], from.q[1], from.q[2], from.lambda[0], from.lambda[1]};
    for (const auto& spring : c.model.ligaments) stretched += ligament_tension(spring, probe) > 0.0;
    EXPECT_GE(stretched, 2);
    // A long step keeps the inertia columns (4 M / dt^2, exact by construction) from drowning the
    // geometric terms in round-off of the differences.
    const double dt = 0.05;
    const numerics::NewmarkOperators<3> ops(from, dt, numerics::NewmarkOptions{});
    Eigen::Matrix<double, 6, 1> u;
    u << from.q + dt * from.qd, from.lambda;
    Eigen::Matrix<double, 6, 1> r;
    Eigen::Matrix<double, 6, 6> jacobian;
    numerics::newmark_residual(system, ops, from.t + dt, u, r, &jacobian);
    for (int j = 0; j < 6; ++j) {
      const double h = (j == 5 ? 1e-3 : 1e-6);
      Eigen::Matrix<double, 6, 1> plus = u, minus = u, r_plus, r_minus;
      plus[j] += h;
      minus[j] -= h;
      numerics::newmark_residual(system, ops, from.t + dt, plus, r_plus, nullptr);
      numerics::newmark_residual(system, ops, from.t + dt, minus, r_minus, nullptr);
      const Eigen::Matrix<double, 6, 1> column = (r_plus - r_minus) / (2.0 * h);
      for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(column[i], jacobian(i, j), 1e-5 * (1.0 + std::abs(jacobian(i, j))))
            << "row " << i << " column " << j << " trial " << trial;
    }
  }
}

class ForwardCaseFile : public ::testing::Test {
 protected:
  std::filesystem::path folder_ =
      std::filesystem::temp_directory_path() /
      ("jointload_forward_case_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { std::filesystem::create_directories(folder_); }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // The bundled case with `from` replaced by `to` (which must occur).
  std::string edited(const std::string& from, const std::string& to) {
    return edited({{from, to}});
  }
  std::string edited(const std::vector<std::pair<std::string, std::string>>& edits) {
    std::ifstream in(bundled_case());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    const std::string path = (folder_ / "case.yaml").string();
    std::ofstream(path) << text;
    return path;
  }

  std::string error_of(const std::string& path) {
    try {
      read_forward_case(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ForwardCaseFile, BundledCaseHoldsTheReportsData) {
  const ForwardCase c = read_forward_case(bundled_case());
  EXPECT_DOUBLE_EQ(c.model.tibia_mass_kg, 3.1479);
  EXPECT_DOUBLE_EQ(c.model.tibia_inertia_kgm2, 4.93719e-2);
  EXPECT_EQ(c.model.femur_profile.degree, 4);
  // Table 8's stiffness by Table 10's labels: the lengthening spring (tibia (0.025, 0.208), the
  // listing's and anatomical AC, Table 10's "PC") has PC's 35 N/mm^2.
  EXPECT_DOUBLE_EQ(c.model.ligaments[kAC].stiffness_N_per_m2, 35e6);
  EXPECT_DOUBLE_EQ(c.model.ligaments[kPC].stiffness_N_per_m2, 30e6);
  EXPECT_DOUBLE_EQ(c.model.ligaments[kAC].tibia_insertion.x(), 0.025);  // the listing's AC
  EXPECT_DOUBLE_EQ(c.model.ligaments[kPC].tibia_insertion.x(), -0.005);
  EXPECT_DOUBLE_EQ(c.dt_s, 1e-4);
  EXPECT_EQ(c.stop_rule, StopRule::TurningPoint);
  EXPECT_FALSE(c.unilateral_contact);
  EXPECT_DOUBLE_EQ(c.hyperextension_limit_deg, 6.0);
}

TEST_F(ForwardCaseFile, MissingFieldNamesFileAndField) {
  const std::string path = edited("  tibia_mass_kg: 3.1479\n", "");
  const std::string message = error_of(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("'model.tibia_mass_kg'"), std::string::npos) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST_F(ForwardCaseFile, MalformedNumberNamesLineAndField) {
  const std::string path = edited("amplitude_N: 20.0", "amplitude_N: twenty");
  const std::string message = error_of(path);
  EXPECT_NE(message.find("'load.amplitude_N'"), std::string::npos) << message;
  EXPECT_NE(message.find("twenty"), std::string::npos) << message;
  EXPECT_NE(message.find(path + ":"), std::string::npos) << message;  // with a line number
}

TEST_F(ForwardCaseFile, BadChoicesAndRangesAreRejected) {
  EXPECT_NE(error_of(edited("shape: rect", "shape: triangle")).find("'load.shape'"),
            std::string::npos);
  EXPECT_NE(error_of(edited("dt_s: 1.0e-4", "dt_s: -1")).find("'solver.dt_s'"), std::string::npos);
  EXPECT_NE(error_of(edited("contact: bilateral", "contact: sticky")).find("'contact'"),
            std::string::npos);
  EXPECT_NE(error_of(edited("    PC: {", "    XX: {")).find("'model.ligaments.PC'"),
            std::string::npos);
  EXPECT_NE(error_of(edited("tibia: [0.008, 0.163]", "tibia: [0.008]")).find("ligaments.MC.tibia"),
            std::string::npos);
}

// Issue 16: a misspelt key is an error naming the closest valid key; a key given twice is an error.
TEST_F(ForwardCaseFile, MisspeltAndDuplicateKeysAreErrors) {
  const std::string misspelt = error_of(edited("contact: bilateral", "contakt: bilateral"));
  EXPECT_NE(misspelt.find("'contact'"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("'contakt'"), std::string::npos) << misspelt;
  const std::string extra =
      error_of(edited("  moment_Nm: 0.0\n", "  moment_Nm: 0.0\n  momnet_Nm: 1.0\n"));
  EXPECT_NE(extra.find("'load.momnet_Nm': unknown key"), std::string::npos) << extra;
  EXPECT_NE(extra.find("'moment_Nm'"), std::string::npos) << extra;
  const std::string twice =
      error_of(edited("  amplitude_N: 20.0\n", "  amplitude_N: 20.0\n  amplitude_N: 40.0\n"));
  EXPECT_NE(twice.find("amplitude_N"), std::string::npos) << twice;
}

TEST_F(ForwardCaseFile, CruciateStiffnessAssignmentIsAnOption) {
  const ForwardCase listing = read_forward_case(
      edited("cruciate_stiffness: table10_labels", "cruciate_stiffness: listing_labels"));
  EXPECT_DOUBLE_EQ(listing.model.ligaments[kAC].stiffness_N_per_m2, 30e6);
  EXPECT_DOUBLE_EQ(listing.model.ligaments[kPC].stiffness_N_per_m2, 35e6);
  EXPECT_DOUBLE_EQ(listing.model.ligaments[kMC].stiffness_N_per_m2, 15e6);
  EXPECT_NE(error_of(edited("cruciate_stiffness: table10_labels", "cruciate_stiffness: anatomy"))
                .find("'model.cruciate_stiffness'"),
            std::string::npos);
  // Without the key every spring carries its own stiffness; with it, the cruciates may not.
  const std::string own = edited("  cruciate_stiffness: table10_labels\n", "");
  EXPECT_NE(error_of(own).find("'model.ligaments.AC.stiffness_N_per_m2'"), std::string::npos);
  const std::string twice =
      edited("femur: [-0.032, 0.024]}", "femur: [-0.032, 0.024], stiffness_N_per_m2: 1.0e6}");
  EXPECT_NE(error_of(twice).find("given twice"), std::string::npos) << error_of(twice);
}

TEST_F(ForwardCaseFile, SeparationAndImpactLawOptions) {
  const ForwardCase bundled_case_ = read_forward_case(bundled_case());
  EXPECT_FALSE(bundled_case_.separation);
  EXPECT_EQ(bundled_case_.impact.law, ImpactLaw::Restitution);
  EXPECT_EQ(bundled_case_.impact.restitution, 0.0);
  const ForwardCase c = read_forward_case(
      edited({{"contact: bilateral", "contact: separating"},
              {"law: restitution", "law: hunt_crossley"},
              {"hunt_crossley_alpha_s_per_m: 0.0", "hunt_crossley_alpha_s_per_m: 0.3"},
              {"capture_speed_m_per_s: 1.0e-3", "capture_speed_m_per_s: 2.0e-3"}}));
  EXPECT_TRUE(c.unilateral_contact);
  EXPECT_TRUE(c.separation);
  EXPECT_EQ(c.impact.law, ImpactLaw::HuntCrossley);
  EXPECT_DOUBLE_EQ(c.impact.hunt_crossley_alpha_s_per_m, 0.3);
  EXPECT_DOUBLE_EQ(c.impact.capture_speed_m_per_s, 2e-3);
  EXPECT_NE(
      error_of(edited("  restitution: 0.0", "  restitution: 1.5")).find("'impact.restitution'"),
      std::string::npos);
  EXPECT_NE(error_of(edited("law: restitution", "law: sticky")).find("'impact.law'"),
            std::string::npos);
  EXPECT_NE(error_of(edited("capture_speed_m_per_s: 1.0e-3", "capture_speed_m_per_s: 0"))
                .find("'impact.capture_speed_m_per_s'"),
            std::string::npos);
}

TEST_F(ForwardCaseFile, IntegratorOption) {
  EXPECT_EQ(read_forward_case(bundled_case()).integrator, Integrator::Newmark);
  EXPECT_EQ(read_forward_case(bundled_case()).newton.alpha_f, 0.0);
  const ForwardCase alpha =
      read_forward_case(edited("integrator: newmark", "integrator: generalized_alpha"));
  EXPECT_EQ(alpha.integrator, Integrator::GeneralizedAlpha);
  EXPECT_DOUBLE_EQ(alpha.newton.alpha_f, 0.8 / 1.8);
  EXPECT_DOUBLE_EQ(alpha.newton.increment_tolerance, 1e-4);  // tolerances kept
  const ForwardCase hht =
      read_forward_case(edited("integrator: newmark", "integrator: hht\n  hht_alpha: 0.1"));
  EXPECT_DOUBLE_EQ(hht.newton.alpha_f, 0.1);
  EXPECT_DOUBLE_EQ(hht.newton.alpha_m, 0.0);
  EXPECT_NE(
      error_of(edited("integrator: newmark", "integrator: euler")).find("'solver.integrator'"),
      std::string::npos);
  EXPECT_NE(error_of(edited("integrator: newmark", "integrator: hht")).find("'solver.hht_alpha'"),
            std::string::npos);
  EXPECT_NE(error_of(edited("integrator: newmark\n  rho_infinity: 0.8",
                            "integrator: generalized_alpha\n  rho_infinity: 2"))
                .find("'solver.rho_infinity'"),
            std::string::npos);
}

TEST_F(ForwardCaseFile, MalformedYamlAndMissingFileAreInputErrors) {
  EXPECT_NE(error_of(edited("model:\n", "model: [\n")).find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of((folder_ / "nope.yaml").string()).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace jointload::lowerlimb
