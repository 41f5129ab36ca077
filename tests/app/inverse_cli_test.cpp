// `jointload inverse` end to end: files, columns, the default subject, and clean failures.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/scratch_path.hpp"

#include "common/table.hpp"

namespace {

namespace fs = std::filesystem;

int run_command(const std::string& arguments, std::string* output = nullptr) {
  const fs::path log = unique_temp_path("jointload_inverse_cli.log");
  const std::string command =
      std::string(JOINTLOAD_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  if (output) {
    std::ifstream in(log);
    std::stringstream buffer;
    buffer << in.rdbuf();
    *output = buffer.str();
  }
  return WEXITSTATUS(status);
}

TEST(InverseCli, DefaultSubjectWritesLoadsSummaryStoAndAudit) {
  const fs::path out = unique_temp_path("jointload_inverse_cli_default");
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_command("inverse -o " + out.string() + " --frames 11 --audit", &log), 0) << log;
  for (const char* file :
       {"loads.csv", "loads.sto", "summary.yaml", "audit_bodies.csv", "audit_loads.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const jointload::Table loads = jointload::read_csv((out / "loads.csv").string());
  EXPECT_EQ(loads.rows(), 11u);
  for (const char* column :
       {"t", "flexion_deg", "tf_axial_bw", "quadriceps_bw", "patellar_ligament_bw",
        "hip_resultant_bw", "LCL_strain", "LCL_N", "tf_torque_valgus_bwm"})
    EXPECT_TRUE(loads.has_column(column)) << column;
  const auto flexion = loads.numbers("flexion_deg");
  EXPECT_DOUBLE_EQ(flexion.front(), 0.0);
  EXPECT_NEAR(flexion.back(), 120.0, 1e-9);  // the bundled sample normal subject
  const jointload::Table bodies = jointload::read_csv((out / "audit_bodies.csv").string());
  EXPECT_EQ(bodies.rows(), 22u);  // femur and tibia on 11 frames
  EXPECT_EQ(bodies.text(0, bodies.require_column("body")), "tibia");
  const std::string summary = jointload::read_text_file((out / "summary.yaml").string());
  EXPECT_NE(summary.find("tf_axial_bw: {peak:"), std::string::npos);
  EXPECT_NE(summary.find("provenance:"), std::string::npos);
  fs::remove_all(out);
}

TEST(InverseCli, BadSubjectFailsWithOneLineAndNoOutput) {
  const fs::path out = unique_temp_path("jointload_inverse_cli_bad");
  fs::remove_all(out);
  const fs::path subject = unique_temp_path("jointload_bad_subject.yaml");
  std::ofstream(subject) << "name: bad\ngroup: normal\nside: sideways\nfacing: left\n";
  std::string log;
  EXPECT_EQ(run_command("inverse " + subject.string() + " -o " + out.string(), &log), 1);
  EXPECT_NE(log.find("jointload: error:"), std::string::npos) << log;
  EXPECT_NE(log.find(subject.string()), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "loads.csv"));
  fs::remove(subject);
}

}  // namespace

TEST(InverseCli, FrameOptionAddsNamedColumnsAndRefusesUnknownFrames) {
  const fs::path out = unique_temp_path("jointload_inverse_cli_frame");
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_command("inverse -o " + out.string() + " --frames 11 --frame jcs", &log), 0) << log;
  const jointload::Table loads = jointload::read_csv((out / "loads.csv").string());
  for (const char* column : {"tf_on_tibia_jcs_e1_N", "tf_on_tibia_jcs_e3_bw",
                             "tf_torque_on_tibia_jcs_e2_Nm", "tf_medial_bw", "tf_lift_off"})
    EXPECT_TRUE(loads.has_column(column)) << column;
  EXPECT_FALSE(fs::exists(out / "audit_bodies.csv"));
  const std::string summary = jointload::read_text_file((out / "summary.yaml").string());
  EXPECT_NE(summary.find("tf_on_tibia_jcs_e1_N: {unit: \"N\", frame: \"jcs\""), std::string::npos)
      << summary;
  fs::remove_all(out);
  EXPECT_EQ(run_command("inverse -o " + out.string() + " --frame pelvis", &log), 1);
  EXPECT_NE(log.find("--frame 'pelvis': expected tibia, femur, ground or jcs"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(out / "loads.csv"));
}
