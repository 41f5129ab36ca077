// `jointload mocap` end to end on the bundled Grand Challenge gait trial, and its bad-input
// behaviour: one line naming the file and field, status 1, no output folder.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/table.hpp"
#include "lowerlimb/mocap_run.hpp"
#include "lowerlimb/mocap_trial.hpp"
#include "tests/app/cli_test_fixture.hpp"
#include "tests/kinematics_input/synthetic_leg.hpp"

namespace jointload {
namespace {

const std::string kSource = JOINTLOAD_SOURCE_DIR;
const std::string kTrials = kSource + "/data/trials/grand_challenge_jw/";
const std::string kSubject = kSource + "/data/subjects/grand_challenge_jw.yaml";

namespace synthetic = kin::synthetic;

// The synthetic leg (tests/kinematics_input/synthetic_leg.hpp) as an OpenSim .trc (mm) and GRF
// .mot, turned into OpenSim's y-up ground, and the same trial in memory. Markers whose names
// start with `blank` are left empty (gaps) in the .trc for the whole trial.
struct TextTrial {
  kin::MotionCaptureTrial trial;
  std::string trc, mot;
};
TextTrial text_trial(const synthetic::Leg& leg, int frames, const std::string& blank = "") {
  kin::MotionCaptureTrial trial;
  trial.source = "walk.trc";
  trial.markers = synthetic::make_trial(leg, frames, 120.0);
  // Synthetic lab (x forward, y left, z up) -> OpenSim ground (x forward, y up, z right).
  const auto to_opensim = [](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(v.x(), v.z(), -v.y());
  };
  for (auto& marker : trial.markers.positions)
    for (Eigen::Vector3d& x : marker) x = to_opensim(x);
  trial.vertical_axis = 1;
  kin::GroundReactionSeries g;
  g.name = "ground_force";
  g.rate_hz = 120.0;
  std::string trc =
      "PathFileType\t4\t(X/Y/Z)\twalk.trc\nDataRate\tCameraRate\tNumFrames\t"
      "NumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n120\t120\t" +
      std::to_string(frames) + "\t" + std::to_string(leg.markers.size()) + "\tmm\t120\t1\t" +
      std::to_string(frames) + "\nFrame#\tTime";
  for (const synthetic::Marker& m : leg.markers) trc += "\t" + m.name + "\t\t";
  trc += "\n\t";
  for (std::size_t m = 0; m < leg.markers.size(); ++m)
    trc += "\tX" + std::to_string(m + 1) + "\tY" + std::to_string(m + 1) + "\tZ" +
           std::to_string(m + 1);
  trc += "\n\n";
  std::string mot = "walk_grf.mot\nversion=1\nnRows=" + std::to_string(frames) +
                    "\nnColumns=10\ninDegrees=yes\nendheader\ntime\tground_force_vx\t"
                    "ground_force_vy\tground_force_vz\tground_force_px\tground_force_py\t"
                    "ground_force_pz\tground_torque_x\tground_torque_y\tground_torque_z\n";
  char cell[64];
  for (int f = 0; f < frames; ++f) {
    const double t = f / 120.0;
    std::snprintf(cell, sizeof cell, "%d\t%.17g", f + 1, t);
    trc += cell;
    for (std::size_t m = 0; m < leg.markers.size(); ++m)
      for (int i = 0; i < 3; ++i) {
        std::snprintf(cell, sizeof cell, "\t%.17g", 1000.0 * trial.markers.positions[m][f][i]);
        trc += leg.markers[m].name.rfind(blank, 0) == 0 && !blank.empty() ? "\t" : cell;
      }
    trc += "\n";
    const synthetic::ConstructionPoses p = synthetic::construction_poses(leg, t);
    const Eigen::Vector3d force(40.0 * std::sin(3 * t), 700.0 + 50.0 * std::sin(5 * t), 10.0);
    const Eigen::Vector3d cop = to_opensim(p.foot.apply(leg.marker("RMidfootSuperior").local));
    const Eigen::Vector3d on_floor(cop.x(), 0.0, cop.z());
    const Eigen::Vector3d torque(0.0, 1.5 * std::cos(t), 0.0);
    g.force_N.push_back(force);
    g.cop_m.push_back(on_floor);
    g.free_moment_Nm.push_back(torque);
    g.loaded.push_back(true);
    std::snprintf(cell, sizeof cell, "%.17g", t);
    mot += cell;
    for (const Eigen::Vector3d* v : {&force, &on_floor, &torque})
      for (int i = 0; i < 3; ++i) {
        std::snprintf(cell, sizeof cell, "\t%.17g", (*v)[i]);
        mot += cell;
      }
    mot += "\n";
  }
  trial.ground_reactions.push_back(g);
  return {trial, trc, mot};
}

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
  for (const char* f :
       {"loads.csv", "loads.sto", "summary.yaml", "report.md", "measured_comparison.csv",
        "tf_axial_vs_time.png", "tf_axial_vs_time.svg", "tf_compartments_vs_time.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const Table loads = read_csv((out / "loads.csv").string());
  for (const char* c :
       {"t", "flexion_deg", "knee_adduction_deg", "tf_axial_N", "tf_ap_N", "tf_ml_N",
        "tf_torque_valgus_Nm", "hip_si_N", "patellar_ligament_N", "quadriceps_N", "tf_axial_bw",
        "muscle_group", "tf_medial_N", "tf_lateral_N"})
    EXPECT_TRUE(loads.has_column(c)) << c;
  // Trial seconds: the C3D's first frame is 218 at 120 Hz, two frames go to the derivatives.
  EXPECT_NEAR(loads.numbers("t").front(), 219.0 / 120.0, 1e-9);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  EXPECT_NEAR(s["body_weight_N"].as<double>(), 66.7 * 9.80665, 1e-9);
  ASSERT_TRUE(s["stance1_rms_error_bw"]);
  ASSERT_TRUE(s["stance1_medial_r_squared"]);  // the eTibia file has medial and lateral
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

// The text route gives the loads of the same trial held in memory.
TEST_F(MocapCli, TrcAndGrfMotRouteMatchesTheTrialInMemory) {
  const synthetic::Leg leg;
  const int frames = 120;
  const TextTrial text = text_trial(leg, frames);
  const kin::MotionCaptureTrial& trial = text.trial;
  const std::string& trc = text.trc;
  const std::string& mot = text.mot;
  const auto trc_file = write("walk.trc", trc);
  const auto mot_file = write("walk_grf.mot", mot);
  const auto subject = write("synthetic.yaml", synthetic::subject_yaml());
  const auto out = dir_ / "walk";
  const CommandResult r = run(trc_file.string() + " --grf " + mot_file.string() + " --subject " +
                              subject.string() + " -o " + out.string() + " --no-filter");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table loads = read_csv((out / "loads.csv").string());
  ASSERT_EQ(loads.rows(), static_cast<std::size_t>(frames - 4));

  lowerlimb::MocapTrialOptions options;
  options.filter = false;
  auto data = std::make_shared<lowerlimb::MocapTrialData>(
      lowerlimb::prepare_mocap_trial(trial, kin::read_mocap_subject(subject.string()), options));
  const lowerlimb::MocapRun memory = lowerlimb::run_mocap_model(data, kin::Sex::Male);
  for (const char* c : {"tf_axial_bw", "tf_ap_bw", "tf_ml_bw", "hip_si_bw", "quadriceps_bw"}) {
    const std::vector<double> a = loads.numbers(c), b = memory.result.table().column(c);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6) << c << " " << i;
  }
}

TEST_F(MocapCli, SegmentWithoutMarkersIsOneLine) {
  const TextTrial text = text_trial(synthetic::Leg(), 120, "RShank");
  const auto trc = write("walk.trc", text.trc);
  const auto mot = write("walk_grf.mot", text.mot);
  const auto subject = write("synthetic.yaml", synthetic::subject_yaml());
  const auto out = dir_ / "out";
  expect_one_line_error(trc.string() + " --grf " + mot.string() + " --subject " + subject.string() +
                            " -o " + out.string(),
                        "RShank");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace jointload
