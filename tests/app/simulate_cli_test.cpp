// `jointload simulate` end to end (app/cmd_simulate.cpp): the files, columns with units and the
// energy books of the bundled double pendulum; options; bad input is one line with no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

class SimulateCli : public CliTest {
 protected:
  SimulateCli() : CliTest("simulate ") {}
  std::string bundled(const std::string& name) const {
    return (fs::path(JOINTLOAD_SOURCE_DIR) / "data" / "models" / name).string();
  }
  std::string edited_pendulum(const std::string& from, const std::string& to) const {
    std::string text = read_text_file(bundled("double_pendulum.yaml"));
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write("pendulum.yaml", text).string();
  }
  void expect_refused(const std::string& arguments, const std::string& fragment) const {
    const fs::path out = dir_ / "out";
    expect_one_line_error(arguments + " -o '" + out.string() + "'", fragment);
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }
};

TEST_F(SimulateCli, BundledDoublePendulumWritesTablesSummaryAndReport) {
  const fs::path out = dir_ / "out";
  const CommandResult r =
      run(bundled("double_pendulum.yaml") + " -o '" + out.string() + "' --duration 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"simulation.csv", "simulation.sto", "summary.yaml", "report.md"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const Table table = read_csv((out / "simulation.csv").string());
  EXPECT_EQ(table.rows(), 501u);
  for (const char* column :
       {"time_s", "shoulder_angle1_deg", "elbow_angle3_deg", "shoulder_angle1_rate_deg_s",
        "kinetic_J", "gravity_J", "total_J", "work_J", "energy_balance_J"})
    EXPECT_NO_THROW(table.require_column(column)) << column;
  // The start is the file's initial state (0.4 rad), and the energy books close.
  EXPECT_NEAR(table.number(0, table.require_column("shoulder_angle1_deg")), 0.4 * 180 / M_PI,
              1e-12);
  double worst = 0.0;
  const int balance = table.require_column("energy_balance_J");
  for (std::size_t row = 0; row < table.rows(); ++row)
    worst = std::max(worst, std::abs(table.number(row, balance)));
  EXPECT_LT(worst, 1e-4);
  const std::string report = read_text_file((out / "report.md").string());
  EXPECT_NE(report.find("double_pendulum.yaml"), std::string::npos);
  EXPECT_NE(report.find("energy balance"), std::string::npos);
  const std::string sto = read_text_file((out / "simulation.sto").string());
  EXPECT_NE(sto.find("inDegrees=yes"), std::string::npos);
}

TEST_F(SimulateCli, OptionsOverrideTheDescriptionsSettings) {
  const fs::path out = dir_ / "out";
  const CommandResult r = run(bundled("double_pendulum.yaml") + " -o '" + out.string() +
                              "' --duration 0.1 --dt 0.002 --integrator generalized-alpha "
                              "--rho-infinity 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_csv((out / "simulation.csv").string()).rows(), 51u);
  const std::string summary = read_text_file((out / "summary.yaml").string());
  EXPECT_NE(summary.find("integrator: generalized-alpha"), std::string::npos) << summary;
  EXPECT_NE(summary.find("rho_infinity: 0.5"), std::string::npos) << summary;
}

TEST_F(SimulateCli, TheTwoLinkArmFileRunsForwardToo) {
  const fs::path out = dir_ / "out";
  const CommandResult r = run(bundled("two_link_arm.yaml") + " -o '" + out.string() + "' -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table table = read_csv((out / "simulation.csv").string());
  EXPECT_NO_THROW(table.require_column("elbow_angle_deg"));
  EXPECT_EQ(table.rows(), 2001u);
}

TEST_F(SimulateCli, BadInputIsOneLineWithNoOutput) {
  expect_refused(edited_pendulum("    child: link2\n", "    chlid: link2\n"),
                 "'joints.elbow.child': missing (is 'chlid' a misspelling of it?)");
  expect_refused(edited_pendulum("parent_at_m: [0, -0.5, 0]", "parent_at: [0, -0.5, 0]"),
                 "did you mean 'parent_at_m'?");
  expect_refused(edited_pendulum("    parent: link1\n", "    parent: link3\n"),
                 "no body 'link3' (did you mean 'link1'?)");
  expect_refused(edited_pendulum("  dt_s: 0.001", "  dt_s: -1"), "'simulation.dt_s'");
  expect_refused(bundled("double_pendulum.yaml") + " --dt 0", "--dt");
  expect_refused(bundled("double_pendulum.yaml") + " --duration nan", "--duration");
  expect_refused((dir_ / "missing.yaml").string(), "missing.yaml");
}

TEST_F(SimulateCli, NewtonFailureNamesTimeReasonAndStateWithNoOutput) {
  // A constraint that holds whatever the motion (the hinge's own point on a plane through it):
  // its row of G is zero, the Newton matrix singular.
  const std::string model = write("redundant.yaml",
                                  "format: jointload-model-1\nname: redundant\n"
                                  "gravity_m_s2: [0, -9.81, 0]\n"
                                  "bodies:\n  rod: {mass_kg: 1, mass_centre_m: [0, -0.5, 0], "
                                  "inertia_kg_m2: [0.1, 0, 0.1]}\n"
                                  "points:\n  pivot: {body: rod, at_m: [0, 0, 0]}\n"
                                  "joints:\n  hinge: {type: revolute, parent: ground, child: "
                                  "rod, axis: [0, 0, 1], initial: {angle_deg: 10}}\n"
                                  "constraints:\n  - {name: pivot_on_floor, type: "
                                  "point_on_plane, point: pivot, normal: [0, 1, 0]}\n")
                                .string();
  expect_refused(model, "did not converge (the Newton-Raphson matrix is singular");
  expect_refused(model, "last converged state at t = 0 s: q = [0.174533]");
}

}  // namespace
}  // namespace jointload
