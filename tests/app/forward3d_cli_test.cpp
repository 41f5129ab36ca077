// `jointload forward3d` end to end (app/cmd_forward3d.cpp): files, columns, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

std::string bundled_case() {
  return read_text_file(
      (fs::path(JOINTLOAD_SOURCE_DIR) / "data" / "forward3d" / "default_case.yaml").string());
}

class Forward3dCli : public CliTest {
 protected:
  Forward3dCli() : CliTest("forward3d ") {}
  // A copy of the bundled case with `from` replaced by `to` (must occur).
  fs::path edited_case(const std::string& from, const std::string& to) {
    std::string text = bundled_case();
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write("case.yaml", text);
  }
  // The one-line error naming `expected`, and no output folder.
  void expect_refused(const std::string& arguments, const std::string& expected) {
    const fs::path out = dir_ / "out";
    expect_one_line_error(arguments + " -o " + out.string(), expected);
    EXPECT_FALSE(fs::exists(out));
  }
  std::string slurp(const fs::path& path) const { return read_text_file(path.string()); }
};

TEST_F(Forward3dCli, DefaultCaseWritesTablesFiguresAndReport) {
  const fs::path out = dir_ / "out";
  const CommandResult r = run("-o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(out / "forward3d.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  for (const char* column :
       {"t_s,tibia_x_m,tibia_y_m,tibia_z_m,euler_z_deg,euler_x_deg,euler_y_deg,flexion_deg,"
        "varus_deg,internal_rotation_deg,medial_contact_N",
        "lateral_contact_N", "medial_femur_x_m", "lateral_tibia_z_m", "lig_ACL_anteromedial_N",
        "lig_PCL_posteromedial_N", "kinetic_J,elastic_J,work_J,energy_lost_J,energy_balance_J"})
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  EXPECT_EQ(first.substr(0, 2), "0,");
  for (const char* file :
       {"forward3d.sto", "summary.yaml", "report.md", "forward3d_motion.png",
        "forward3d_contact_forces.png", "forward3d_energy.png", "forward3d_ligament_forces.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const std::string summary = slurp(out / "summary.yaml");
  EXPECT_NE(summary.find("peak_medial_contact_N:"), std::string::npos) << summary;
  EXPECT_NE(summary.find("max_energy_balance_pct:"), std::string::npos);
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("Peak lateral contact force"), std::string::npos);
}

TEST_F(Forward3dCli, OptionsOverrideTheCase) {
  const fs::path out = dir_ / "out";
  const CommandResult r = run("-o " + out.string() +
                              " --pulse sine --anterior 60 --varus 1 --duration 0.1 --dt 2e-4 "
                              "--end-time 0.02 --no-plots");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("sine, t0 = 0.1 s, anterior 60 N, varus 1 N m"), std::string::npos)
      << report;
  EXPECT_FALSE(fs::exists(out / "forward3d_motion.png"));
}

TEST_F(Forward3dCli, UnknownKeyIsOneLineWithNoOutput) {
  expect_refused(edited_case("  rule: end_time", "  rul: end_time").string(), "rul");
}

TEST_F(Forward3dCli, MalformedValuesAreRefused) {
  expect_refused(edited_case("dt_s: 1.0e-4", "dt_s: -1").string(), "dt_s");
  expect_refused(edited_case("anterior_N: 20.0", "anterior_N: fast").string(), "anterior_N");
  expect_refused(edited_case("contact: bilateral", "contact: sticky").string(), "contact");
  expect_refused(
      edited_case("surfaces: surfaces/engin1982_surfaces_3d.csv", "surfaces: no_such_surfaces.csv")
          .string(),
      "no_such_surfaces.csv");
  expect_refused("--dt nan", "--dt");
  expect_refused("--end-time -1", "--end-time");
}

TEST_F(Forward3dCli, NoContactPoseIsOneLineWithNoOutput) {
  expect_refused(edited_case("flexion_deg: 10.0", "flexion_deg: 40.0").string(), "flexion 40");
}

}  // namespace
}  // namespace jointload
