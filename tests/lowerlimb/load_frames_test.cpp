#include "lowerlimb/load_frames.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "lowerlimb/inverse_run.hpp"

namespace jointload::lowerlimb {
namespace {

LoadedSubject sample() {
  return load_subject(
      (std::filesystem::path(JOINTLOAD_SOURCE_DIR) / "data/subjects/sample_normal.yaml").string());
}

// Every frame's components are the same vector: the norm is the resultant, the ground components
// rotated back by the bodies' orientations (from an independent audit run) give the tibia
// components, and the JCS e3 projection is the tibia axis-2 component (e3 = tibia long axis).
TEST(LoadFrames, SameForceInEveryFrame) {
  const LoadedSubject s = sample();
  InverseRunOptions options;
  options.frames = 21;
  options.audit = true;
  const InverseRun base = run_inverse(s.subject, s.kinematics, options);
  const double bw = s.subject.body_weight_N;
  for (const LoadFrame frame : {LoadFrame::femur, LoadFrame::ground, LoadFrame::jcs}) {
    options.frame = frame;
    options.audit = false;
    const InverseRun run = run_inverse(s.subject, s.kinematics, options);
    EXPECT_TRUE(run.result.audit_bodies.rows.empty());  // not asked for
    const std::string name = load_frame_name(frame);
    const char* const* axes = nullptr;
    static const char *xyz[3] = {"x", "y", "z"}, *n[3] = {"n1", "n2", "n3"},
                      *e[3] = {"e1", "e2", "e3"};
    axes = frame == LoadFrame::ground ? n : frame == LoadFrame::jcs ? e : xyz;
    std::vector<std::vector<double>> c(3);
    for (int k = 0; k < 3; ++k)
      c[k] = run.result.column("tf_on_tibia_" + name + "_" + axes[k] + "_N");
    EXPECT_NO_THROW(run.result.column("tf_on_tibia_" + name + "_" + axes[0] + "_bw"));
    const std::vector<double> resultant = base.result.column("tf_resultant_N");
    const std::vector<double> axial = base.result.column("tf_axial_N");
    for (std::size_t f = 0; f < resultant.size(); ++f) {
      const Eigen::Vector3d v(c[0][f], c[1][f], c[2][f]);
      if (frame != LoadFrame::jcs) {
        EXPECT_NEAR(v.norm(), resultant[f], 1e-9 * bw) << name;
      } else {
        EXPECT_NEAR(v[2], -axial[f], 1e-9 * bw) << "e3, frame " << f;
      }
    }
  }
  // Ground components back in tibia axes by the audit's tibia rotation.
  options.frame = LoadFrame::ground;
  const InverseRun ground = run_inverse(s.subject, s.kinematics, options);
  const NumericTable& bodies = base.result.audit_bodies;
  const std::vector<double> ap = base.result.column("tf_ap_N"), ml = base.result.column("tf_ml_N"),
                            axial = base.result.column("tf_axial_N");
  const std::vector<double> g1 = ground.result.column("tf_on_tibia_ground_n1_N"),
                            g2 = ground.result.column("tf_on_tibia_ground_n2_N"),
                            g3 = ground.result.column("tf_on_tibia_ground_n3_N");
  std::size_t r11 = 0, body = 0;
  for (std::size_t k = 0; k < bodies.columns.size(); ++k) {
    if (bodies.columns[k] == "R11") r11 = k;
    if (bodies.columns[k] == "body_id") body = k;
  }
  std::size_t f = 0;
  for (const auto& row : bodies.rows) {
    if (base.result.audit_body_names.at(static_cast<std::size_t>(row[body])) != "tibia") continue;
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = row[r11 + static_cast<std::size_t>(3 * i + j)];
    const Eigen::Vector3d local = r.transpose() * Eigen::Vector3d(g1[f], g2[f], g3[f]);
    EXPECT_NEAR(local[0], -ap[f], 1e-9 * bw);
    EXPECT_NEAR(local[1], -axial[f], 1e-9 * bw);
    EXPECT_NEAR(local[2], ml[f], 1e-9 * bw);
    ++f;
  }
  EXPECT_EQ(f, g1.size());
}

TEST(LoadFrames, UnknownFrameNamesTheOption) {
  try {
    load_frame_from_text("pelvis", "--frame");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--frame 'pelvis': expected tibia, femur, ground or jcs"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace jointload::lowerlimb
