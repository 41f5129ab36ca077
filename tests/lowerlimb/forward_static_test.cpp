// Static equilibrium of pre-strained ligaments (lowerlimb/forward_knee_static.hpp), checked by an
// independent force and moment balance, and as the start of a forward run.
#include "lowerlimb/forward_knee_static.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/forward_run.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {
namespace {

ForwardCase prestrained() {
  ForwardCase c =
      read_forward_case(std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward/default_case.yaml");
  const double strains[kLigamentCount] = {0.02, 0.03, 0.01, 0.025};
  for (int j = 0; j < kLigamentCount; ++j) c.model.ligaments[j].initial_strain = strains[j];
  return c;
}

// Newton-Euler of the tibia at rest written out from the pose alone: every ligament's tension
// along its line, the contact force along the femur's normal at the femoral contact point.
TEST(ForwardStatic, EquilibriumBalancesEveryForceAndMomentOnTheTibia) {
  const ForwardCase c = prestrained();
  ForwardKneeModel model = c.model;
  const KneePose given = initial_pose(model, c.initial_xc_m, c.initial_xpc_m);
  set_slack_lengths(model, given);
  const StaticStart eq = static_equilibrium(model, given, "test");
  EXPECT_GT(eq.contact_N, 1.0);  // the taut ligaments press the tibia on
  const KneePose& pose = eq.pose;
  const Eigen::Vector2d centre(pose.x0, pose.y0);
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double moment = 0.0, largest = 0.0;
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  for (const LigamentSpring& s : model.ligaments) {
    const Eigen::Vector2d insertion = tibia_point(s.tibia_insertion, pose.x0, pose.y0, pose.alpha);
    const Eigen::Vector2d pull =
        ligament_tension(s, pose) * (s.femur_origin - insertion).normalized();
    force += pull;
    moment += cross(insertion - centre, pull);
    largest = std::max(largest, pull.norm());
  }
  EXPECT_GT(largest, 1.0);
  const double p = model.femur_profile.slope(pose.xc);
  const Eigen::Vector2d femur_point(pose.xc, model.femur_profile.value(pose.xc));
  const Eigen::Vector2d normal = Eigen::Vector2d(-p, 1.0).normalized();
  force += eq.contact_N * normal;
  moment += cross(femur_point - centre, eq.contact_N * normal);
  EXPECT_LT(force.norm(), 1e-8 * largest);
  EXPECT_LT(std::abs(moment), 1e-9 * largest);
  // The tibial contact point lies on the femoral one and the tangents are parallel.
  const Eigen::Vector2d tibia_contact = tibia_point(
      Eigen::Vector2d(pose.xpc, model.tibia_profile.value(pose.xpc)), pose.x0, pose.y0, pose.alpha);
  EXPECT_LT((tibia_contact - femur_point).norm(), 1e-12);
  const double q = model.tibia_profile.slope(pose.xpc);
  const Eigen::Vector2d tibia_tangent =
      Eigen::Vector2d(std::cos(pose.alpha) - q * std::sin(pose.alpha),
                      std::sin(pose.alpha) + q * std::cos(pose.alpha))
          .normalized();
  EXPECT_LT(std::abs(tibia_tangent.dot(normal)), 1e-12);
}

// With no load the dynamic model stays at the equilibrium: it is a rest state of the equations
// of motion, not only of the static rows.
TEST(ForwardStatic, UnloadedRunFromTheEquilibriumStaysAtRest) {
  ForwardCase c = prestrained();
  c.pulse.amplitude_N = 0.0;
  c.stop_rule = StopRule::EndTime;
  c.end_time_s = 0.05;
  // Generalized-alpha: the trapezoidal rule leaves the multiplier's period-2-steps mode undamped,
  // and rounding-level constraint errors (4 m eps / dt^2 ~ 6e-6 N each) add up in it over the
  // steps (5e-5 N after 500); numerics/newmark.hpp.
  c.integrator = Integrator::GeneralizedAlpha;
  c.newton = numerics::generalized_alpha(0.8, c.newton);
  const ForwardRun run = run_forward(c);
  ASSERT_TRUE(run.ok()) << run.message;
  const std::vector<double> flexion = run.table.column("flexion_deg");
  const std::vector<double> contact = run.table.column("contact_N");
  for (std::size_t i = 1; i < flexion.size(); ++i) {
    EXPECT_NEAR(flexion[i], flexion.front(), 1e-8);  // deg, 2e-10 relative
    // Rounding: a contact row solved to ~5e-15 m answers with 4 m eps / dt^2 ~ 6e-6 N; a start
    // N off by 1e-4 relative fails this (tried once).
    EXPECT_NEAR(contact[i], contact.front(), 1e-6 * std::abs(contact.front()));
  }
  EXPECT_GT(contact.front(), 1.0);
}

// The pulse acting from the pre-strained start: energy is conserved from the start's stored
// energy on (drift measured against the work of the pulse), and the pre-strain stiffens the knee.
TEST(ForwardStatic, PrestrainedRunConservesEnergyAndExtendsLess) {
  ForwardCase c = prestrained();
  c.hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();
  const ForwardRun strained = run_forward(c);
  ASSERT_TRUE(strained.ok()) << strained.message;
  EXPECT_LT(strained.summary.max_drift_pct, 0.01);
  ForwardCase slack = c;
  for (LigamentSpring& s : slack.model.ligaments) s.initial_strain = 0.0;
  const ForwardRun reference = run_forward(slack);
  ASSERT_TRUE(reference.ok()) << reference.message;
  const double strained_range =
      strained.summary.start_flexion_deg - strained.summary.min_flexion_deg;
  const double reference_range =
      reference.summary.start_flexion_deg - reference.summary.min_flexion_deg;
  EXPECT_LT(strained_range, reference_range);
  EXPECT_GT(strained.summary.min_contact_N, reference.summary.min_contact_N);
}

TEST(ForwardStatic, InitialStrainOutOfRangeIsAnErrorNamingTheField) {
  const std::string path = ::testing::TempDir() + "/strain_case.yaml";
  std::ifstream in(std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward/default_case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "MC: {tibia: [0.008, 0.163],";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "MC: {initial_strain: 0.7, tibia: [0.008, 0.163],");
  std::ofstream(path) << text;
  try {
    read_forward_case(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial_strain"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jointload::lowerlimb
