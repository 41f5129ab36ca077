#include "lowerlimb/inverse_model.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/error.hpp"
#include "common/table.hpp"
#include "kinematics_input/registration_table.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "lowerlimb/patella.hpp"
#include "model/ligament_set.hpp"
#include "model/solve.hpp"

namespace jointload::lowerlimb {
namespace {

std::string subject_path(const std::string& name) {
  return (std::filesystem::path(JOINTLOAD_SOURCE_DIR) / "data" / "subjects" / name).string();
}

// Newton-Euler of every body on every frame, from the audit tables only (not from kane::).
void expect_newton_euler(const InverseRun& run, double tolerance_bw) {
  const NumericTable& bodies = run.result.audit_bodies;
  const NumericTable& loads = run.result.audit_loads;
  ASSERT_FALSE(bodies.rows.empty());
  auto col = [](const NumericTable& t, const std::string& name) {
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  auto vec = [&](const NumericTable& t, const std::vector<double>& row, const std::string& first) {
    const std::size_t c = col(t, first);
    return Eigen::Vector3d(row[c], row[c + 1], row[c + 2]);
  };
  const double bw = run.body_weight_N;
  double worst_force = 0, worst_moment = 0;
  std::size_t load_row = 0;
  for (const auto& b : bodies.rows) {
    const double frame = b[col(bodies, "frame")];
    const double body = b[col(bodies, "body_id")];
    const double mass = b[col(bodies, "mass_kg")];
    const Eigen::Vector3d com = vec(bodies, b, "com_x_m");
    Eigen::Matrix3d r, inertia;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        r(i, j) = b[col(bodies, "R11") + 3 * i + j];
        inertia(i, j) = b[col(bodies, "I11") + 3 * i + j];
      }
    const Eigen::Matrix3d inertia_n = r * inertia * r.transpose();
    const Eigen::Vector3d w = vec(bodies, b, "w_x_rad_s");
    const Eigen::Vector3d alpha = vec(bodies, b, "alpha_x_rad_s2");
    Eigen::Vector3d force = -mass * vec(bodies, b, "acom_x_m_s2");
    Eigen::Vector3d moment = -(inertia_n * alpha + w.cross(inertia_n * w));
    int count = 0;
    for (std::size_t i = 0; i < loads.rows.size(); ++i) {
      const auto& l = loads.rows[i];
      if (l[col(loads, "frame")] != frame || l[col(loads, "body_id")] != body) continue;
      const Eigen::Vector3d f = vec(loads, l, "fx_N");
      force += f;
      moment += (vec(loads, l, "px_m") - com).cross(f) + vec(loads, l, "tx_Nm");
      ++count;
    }
    (void)load_row;
    EXPECT_GT(count, 5);
    worst_force = std::max(worst_force, force.norm() / bw);
    worst_moment = std::max(worst_moment, moment.norm() / bw);
  }
  EXPECT_LT(worst_force, tolerance_bw);
  EXPECT_LT(worst_moment, tolerance_bw);
  std::cout << "Newton-Euler residual max: force " << worst_force << " BW, moment " << worst_moment
            << " BW m\n";
}

TEST(InverseModel, NewtonEulerResidualsVanishOnBundledSubjects) {
  for (const char* name : {"sample_normal.yaml", "sample_tka.yaml", "cohort_normal_03.yaml"}) {
    const LoadedSubject s = load_subject(subject_path(name));
    InverseRunOptions options;
    options.frames = 41;
    options.audit = true;
    const InverseRun run = run_inverse(s.subject, s.kinematics, options);
    SCOPED_TRACE(name);
    expect_newton_euler(run, 1e-9);
  }
}

// Frames are solved in blocks on several threads (model::RunOptions::threads): the same bytes as
// one thread, and as the frame-by-frame serial run with the audit (which stays serial), over a
// run of several blocks.
TEST(InverseModel, ThreadCountDoesNotChangeTheResult) {
  const LoadedSubject s = load_subject(subject_path("sample_normal.yaml"));
  InverseRunOptions options;
  options.frames = 9001;  // three blocks of 4096 frames
  options.threads = 1;
  const InverseRun one = run_inverse(s.subject, s.kinematics, options);
  options.threads = 3;
  const InverseRun three = run_inverse(s.subject, s.kinematics, options);
  options.threads = 1;
  options.audit = true;
  const InverseRun serial = run_inverse(s.subject, s.kinematics, options);
  ASSERT_EQ(one.result.values.size(), 9001u * one.result.schema.columns.size());
  EXPECT_EQ(one.result.values, three.result.values);
  EXPECT_EQ(one.result.values, serial.result.values);
  EXPECT_EQ(one.result.warnings, three.result.warnings);
  EXPECT_EQ(one.result.max_condition_estimate, three.result.max_condition_estimate);
  EXPECT_EQ(one.result.max_condition_estimate, serial.result.max_condition_estimate);
  const NumericTable a = one.result.table(), b = three.result.table();
  EXPECT_EQ(a.rows, b.rows);
}

// loads_view reads the run's loads table in place: the columns and every number (bit for bit) of
// the table built row by row.
TEST(InverseModel, LoadsViewIsTheLoadsTable) {
  const LoadedSubject s = load_subject(subject_path("sample_normal.yaml"));
  InverseRunOptions options;
  options.frames = 301;
  const InverseRun run = run_inverse(s.subject, s.kinematics, options);
  const NumericTable table = run.result.table();
  const NumericTableView view = loads_view(run);
  ASSERT_EQ(view.columns(), table.columns);
  ASSERT_EQ(view.row_count(), table.rows.size());
  ASSERT_GT(table.columns.size(), run.result.schema.columns.size());  // normalised copies too
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const double in_view = view.value(r, c);
      ASSERT_EQ(std::memcmp(&in_view, &table.rows[r][c], sizeof in_view), 0)
          << table.columns[c] << " row " << r;
    }
}

// The same registration expressed for a right knee facing left and a left knee facing right.
TEST(InverseModel, MirroredSubjectGivesIdenticalLoads) {
  const LoadedSubject base = load_subject(subject_path("sample_normal.yaml"));
  const Table table = read_csv(base.subject.registration_path);
  // right/facing left -> left/facing right: image angles about axis i scale by
  // (det m_i)_RL / (det m_i)_LR = (+1, -1, -1); femur_pos components by m_i ratio = (-1, 1, 1).
  std::ostringstream mirrored;
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    mirrored << (c ? "," : "") << table.columns[c];
  mirrored << '\n';
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const std::string& name = table.columns[c];
      double v = table.number(r, static_cast<int>(c));
      if (name == "tibia_rot_n2_deg" || name == "tibia_rot_n3_deg" || name == "femur_rot_2_deg" ||
          name == "femur_pos_x_mm")
        v = -v;
      mirrored << (c ? "," : "") << format_number(v);
    }
    mirrored << '\n';
  }
  kin::Subject right = base.subject;
  right.fluoroscope_rotation_deg = 4.0;
  kin::Subject left = right;
  left.side = kin::Side::Left;
  left.facing = kin::Facing::Right;
  left.fluoroscope_rotation_deg = -4.0;
  const kin::RegistrationTable mirrored_table =
      kin::registration_from_table(parse_csv(mirrored.str(), "mirrored.csv"));
  const kin::FittedKinematics right_kin = kin::FittedKinematics::from_subject(right);
  const kin::FittedKinematics left_kin =
      kin::FittedKinematics::from_registration(mirrored_table, left.max_flexion_deg);
  InverseRunOptions options;
  options.frames = 25;
  const NumericTable a = run_inverse(right, right_kin, options).result.table();
  const NumericTable b = run_inverse(left, left_kin, options).result.table();
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r)
    for (std::size_t c = 0; c < a.columns.size(); ++c)
      EXPECT_NEAR(a.rows[r][c], b.rows[r][c], 1e-7 * (1 + std::abs(a.rows[r][c])))
          << a.columns[c] << " row " << r;
  // The mirror is not the identity: the same table read as a left knee gives other loads.
  kin::Subject wrong = right;
  wrong.side = kin::Side::Left;
  const NumericTable c = run_inverse(wrong, right_kin, options).result.table();
  const auto ml_a = a.column("tf_ml_N");
  const auto ml_c = c.column("tf_ml_N");
  double difference = 0;
  for (std::size_t r = 0; r < ml_a.size(); ++r)
    difference = std::max(difference, std::abs(ml_a[r] - ml_c[r]));
  EXPECT_GT(difference, 1.0);
}

// Static posture: everything at rest, straight knee, vertical bones, no ligaments, quadriceps
// and patella along the tibial axis. Kane's solution must reduce to two free-body diagrams.
TEST(InverseModel, StaticPostureReducesToHandStatics) {
  const double ground = 400.0;
  const std::filesystem::path override_file =
      std::filesystem::temp_directory_path() /
      ("jointload_static_posture_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(override_file);
    out << "quadriceps_angle_deg: {at_t0: 0, per_unit_t: 0}\n"
        << "ground_reaction_N: {posterior: [0], superior: [" << ground << "], lateral: [0]}\n"
        << "ligaments:\n";
    for (const char* b : {"MCL_anterior", "MCL_oblique", "MCL_deep", "LCL", "ACL_anteromedial",
                          "ACL_posterolateral", "PCL_anterolateral", "PCL_posteromedial"})
      out << "  " << b << ": {stiffness_N: 0}\n";
  }
  kin::Subject subject;
  subject.name = "static";
  subject.side = kin::Side::Left;
  subject.facing = kin::Facing::Left;
  subject.body_weight_N = 757;
  subject.max_flexion_deg = 20;
  subject.parameters_path = override_file.string();
  kin::FittedKinematics kinematics;  // every channel zero and no flexion: at rest ...
  kinematics.set_polynomial(kin::Channel::FemurPosY, {60.0});  // ... with the KJCs coincident
  const InverseModel m = build_inverse_model(subject, kinematics);
  std::filesystem::remove(override_file);
  model::Data data(m.model);
  ASSERT_TRUE(model::solve_frame(m.model, data, 0.5).ok());
  const auto x = [&](const char* name) { return data.quantity(m.model, name); };

  // The geometry, read straight from the parameter file (not through the model).
  const YAML::Node p = YAML::LoadFile(default_parameters_path());
  const auto vec = [](const YAML::Node& n) {
    return Eigen::Vector3d(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
  };
  const double g = p["gravity_m_s2"].as<double>();
  const double mt = p["shank"]["mass_kg"].as<double>(), mf = p["thigh"]["mass_kg"].as<double>();
  const Eigen::Vector3d ankle = vec(p["tibia_landmarks_m"]["ankle_centre"]);
  const Eigen::Vector3d tub = vec(p["tibia_landmarks_m"]["tibial_tuberosity"]);
  const Eigen::Vector3d gt = p["shank"]["mass_centre_from_knee_m"].as<double>() *
                             vec(p["tibia_landmarks_m"]["malleoli_midpoint"]).normalized();
  const Eigen::Vector3d hip = vec(p["femur_landmarks_m"]["hip_centre"]);
  const Eigen::Vector3d vi = vec(p["femur_landmarks_m"]["quadriceps_origin"]);
  const Eigen::Vector3d gf = p["thigh"]["mass_centre_from_knee_m"].as<double>() * hip.normalized();
  // Tibia, moments about the contact (the knee joint centre): z gives F_PL, x gives T_TF1.
  const double f_pl = -(ankle.x() * ground - gt.x() * mt * g) / tub.x();
  const double t1 = ankle.z() * ground - gt.z() * mt * g + tub.z() * f_pl;
  const double tol = 1e-9 * 757;
  EXPECT_NEAR(x("F_PL"), f_pl, tol);
  EXPECT_NEAR(x("F_TF1"), 0.0, tol);
  EXPECT_NEAR(x("F_TF2"), -(ground + f_pl - mt * g), tol);
  EXPECT_NEAR(x("F_TF3"), 0.0, tol);
  EXPECT_NEAR(x("T_TF1"), t1, tol);
  EXPECT_NEAR(x("T_TF2"), 0.0, tol);
  EXPECT_NEAR(x("quadriceps"), f_pl, tol);  // q along p: c_Q = 1
  EXPECT_NEAR(x("patellofemoral_normal"), 0.0, tol);
  // Femur: the hip carries both weights minus the ground reaction; moments about the hip.
  EXPECT_NEAR(x("F_H1"), 0.0, tol);
  EXPECT_NEAR(x("F_H2"), (mt + mf) * g - ground, tol);
  EXPECT_NEAR(x("F_H3"), 0.0, tol);
  const Eigen::Vector3d tf(x("F_TF1"), x("F_TF2"), x("F_TF3"));
  const Eigen::Vector3d t_tf(x("T_TF1"), x("T_TF2"), 0.0);
  const Eigen::Vector3d sum = (Eigen::Vector3d::Zero() - hip).cross(-tf) +
                              (vi - hip).cross(Eigen::Vector3d(0, -f_pl, 0)) +
                              (gf - hip).cross(Eigen::Vector3d(0, -mf * g, 0)) - t_tf;
  EXPECT_NEAR(x("T_H1"), -sum.x(), tol);
  EXPECT_NEAR(x("T_H2"), -sum.y(), tol);
  EXPECT_NEAR(x("T_H3"), -sum.z(), tol);
}

TEST(InverseModel, LigamentsCarryNoForceBelowReferenceLength) {
  const LoadedSubject s = load_subject(subject_path("sample_normal.yaml"));
  const InverseModel m = build_inverse_model(s.subject, s.kinematics);
  const model::LigamentSet* set = model::ligament_set(m.model);
  ASSERT_NE(set, nullptr);
  ASSERT_EQ(set->bundles().size(), 8u);
  model::Data data(m.model);
  int slack = 0, taut = 0;
  for (int i = 0; i <= 50; ++i) {
    ASSERT_TRUE(model::solve_frame(m.model, data, i / 50.0).ok());
    for (const model::LigamentBundle& b : set->bundles()) {
      const double strain = data.quantity(b.strain_slot);
      const double expected_strain =
          (data.quantity(b.length_slot) - b.reference_length_m) / b.reference_length_m;
      EXPECT_NEAR(strain, expected_strain, 1e-15);
      if (strain <= 0) {
        EXPECT_EQ(data.quantity(b.force_slot), 0.0);
        ++slack;
      } else {
        EXPECT_NEAR(data.quantity(b.force_slot), b.stiffness * strain * strain, 1e-9);
        ++taut;
      }
    }
  }
  EXPECT_GT(slack, 0);
  EXPECT_GT(taut, 0);
  // At full extension the strain is the extension ratio minus one (Table C.3).
  model::solve_frame(m.model, data, 0.0);
  for (const model::LigamentBundle& b : set->bundles())
    EXPECT_NEAR(data.quantity(b.strain_slot), b.reference_length_ratio - 1.0, 1e-12);
}

TEST(InverseModel, CruciatesAreRemovedWhenAbsent) {
  const LoadedSubject tka = load_subject(subject_path("sample_tka.yaml"));
  EXPECT_FALSE(tka.subject.acl_present);
  const InverseModel m = build_inverse_model(tka.subject, tka.kinematics);
  const model::LigamentSet* set = model::ligament_set(m.model);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->bundles().size(), 4u);
  for (const model::LigamentBundle& b : set->bundles()) EXPECT_EQ(b.group, "none");
  InverseRunOptions options;
  options.frames = 5;
  const InverseRun run = run_inverse(m, options);
  EXPECT_THROW(run.result.column("ACL_anteromedial_N"), InputError);
  EXPECT_NO_THROW(run.result.column("LCL_N"));
}

TEST(InverseModel, BadInputsAreReported) {
  EXPECT_THROW(load_subject("/nonexistent/subject.yaml"), InputError);
  const LoadedSubject s = load_subject(subject_path("sample_normal.yaml"));
  InverseRunOptions options;
  options.frames = 1;
  EXPECT_THROW(run_inverse(s.subject, s.kinematics, options), InputError);
  // A quadriceps line perpendicular to the patella leaves no patella statics.
  PatellaGeometry g;
  patella_directions(0.1, 0.2, g);
  g.quadriceps_direction = g.anterior_normal;
  PatellaCoefficients c;
  EXPECT_FALSE(patella_coefficients(g, c));
  g.quadriceps_direction = g.axis;
  EXPECT_TRUE(patella_coefficients(g, c));
}

}  // namespace
}  // namespace jointload::lowerlimb

namespace jointload::lowerlimb {
namespace {

double peak_flexion(const NumericTable& t, const std::string& column, double* value) {
  const auto v = t.column(column);
  const auto f = t.column("flexion_deg");
  std::size_t best = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > std::abs(v[best])) best = i;
  *value = v[best];
  return f[best];
}

// Outten 3.1 on the reconstructed sample normal subject: the thesis's ranges (see the report for
// the numbers side by side): axial TF ~1.61 BW near 120 deg, quadriceps and PF normal ~6 BW, hip
// resultant peak below 1 BW, cruciates loaded only near extension (zero by 30 deg), pACL 12.9 N,
// pPCL 22.7 N, LCL 5.3 N at extension.
TEST(InverseModel, SampleNormalIsInTheThesisRange) {
  const LoadedSubject s = load_subject(
      (std::filesystem::path(JOINTLOAD_SOURCE_DIR) / "data/subjects/sample_normal.yaml").string());
  const NumericTable loads = run_inverse(s.subject, s.kinematics, {}).result.table();
  double value = 0;
  EXPECT_GT(peak_flexion(loads, "tf_axial_bw", &value), 110.0);
  EXPECT_NEAR(value, 1.61, 0.2);
  peak_flexion(loads, "quadriceps_bw", &value);
  EXPECT_NEAR(value, 6.0, 1.0);
  peak_flexion(loads, "pf_normal_bw", &value);
  EXPECT_NEAR(value, 6.0, 1.0);
  peak_flexion(loads, "hip_resultant_bw", &value);
  EXPECT_LT(value, 1.0);
  const auto flexion = loads.column("flexion_deg");
  for (const char* bundle : {"ACL_anteromedial_N", "ACL_posterolateral_N", "PCL_anterolateral_N",
                             "PCL_posteromedial_N"}) {
    const auto force = loads.column(bundle);
    for (std::size_t i = 0; i < force.size(); ++i)
      if (flexion[i] > 30.0) {
        EXPECT_EQ(force[i], 0.0) << bundle << " at " << flexion[i];
      }
  }
  EXPECT_NEAR(loads.column("ACL_posterolateral_N").front(), 12.9, 0.5);
  EXPECT_NEAR(loads.column("PCL_posteromedial_N").front(), 22.7, 0.5);
  EXPECT_NEAR(loads.column("LCL_N").front(), 5.3, 0.5);
}

}  // namespace
}  // namespace jointload::lowerlimb
