// `jointload mocap` end to end on the bundled Grand Challenge gait trial, and its bad-input
// behaviour: one line naming the file and field, status 1, no output folder.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

const std::string kSource = JOINTLOAD_SOURCE_DIR;
const std::string kTrials = kSource + "/data/trials/grand_challenge_jw/";
const std::string kSubject = kSource + "/data/subjects/grand_challenge_jw.yaml";

class MocapCli : public CliTest {
 protected:
  MocapCli() : CliTest("mocap ") {}

  // The bundled JW subject with `from` replaced by `to`.
  std::filesystem::path edited_subject(const std::string& from, const std::string& to) const {
    std::string text = read_text_file(kSubject);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write("jw.yaml", text);
  }
};

TEST_F(MocapCli, GaitTrialEndToEndWithTheMeasuredForce) {
  const auto out = dir_ / "gait";
  const CommandResult r =
      run(kTrials + "jw_ngait_og3.c3d --subject " + kSubject + " -o " + out.string() +
          " --measured " + kTrials + "jw_ngait_og3_knee_forces_N.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"loads.csv", "loads.sto", "summary.yaml", "report.md",
                        "measured_comparison.csv", "tf_axial_vs_time.png", "tf_axial_vs_time.svg"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const Table loads = read_csv((out / "loads.csv").string());
  for (const char* c : {"t", "flexion_deg", "knee_adduction_deg", "tf_axial_N", "tf_ap_N",
                        "tf_ml_N", "tf_torque_valgus_Nm", "hip_si_N", "patellar_ligament_N",
                        "quadriceps_N", "tf_axial_bw", "muscle_group"})
    EXPECT_TRUE(loads.has_column(c)) << c;
  // Trial seconds: the C3D's first frame is 218 at 120 Hz, two frames go to the derivatives.
  EXPECT_NEAR(loads.numbers("t").front(), 219.0 / 120.0, 1e-9);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  EXPECT_NEAR(s["body_weight_N"].as<double>(), 66.7 * 9.80665, 1e-9);
  ASSERT_TRUE(s["stance1_rms_error_bw"]);
  EXPECT_GT(s["stance1_r_squared"].as<double>(), 0.0);
  EXPECT_GT(s["stance1_peak_predicted_bw"].as<double>(), 1.0);  // a walking knee: well above 1 BW
}

TEST_F(MocapCli, SubjectNamingAMarkerTheTrialLacksIsOneLine) {
  const auto subject = edited_subject("[RThighSuperior, RThighInferior, RThighLateral]",
                                      "[RThighSuperior, RThighInferior, RThighNowhere]");
  const auto out = dir_ / "out";
  expect_one_line_error(
      kTrials + "jw_ngait_og3.c3d --subject " + subject.string() + " -o " + out.string(),
      "RThighNowhere");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(MocapCli, NoPlateUnderTheFootIsOneLine) {
  const auto subject = edited_subject("reference_shape: mean",
                                      "reference_shape: mean\nforce_plates: {FP1: none, FP2: "
                                      "none, FP3: none}");
  const auto out = dir_ / "out";
  expect_one_line_error(
      kTrials + "jw_ngait_og3.c3d --subject " + subject.string() + " -o " + out.string(),
      "jw_ngait_og3.c3d");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(MocapCli, MeasuredForceWithoutItsColumnIsOneLine) {
  const auto measured = write("m.csv", "time_s,force_N\n1,2\n2,3\n");
  const auto out = dir_ / "out";
  expect_one_line_error(kTrials + "jw_ngait_og3.c3d --subject " + kSubject + " -o " + out.string() +
                            " --measured " + measured.string(),
                        "total_N");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace jointload
