#include "lowerlimb/compartment_split.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/table.hpp"
#include "kinematics_input/registration_table.hpp"
#include "lowerlimb/conventions.hpp"
#include "lowerlimb/inverse_run.hpp"

namespace jointload::lowerlimb {
namespace {

std::string subject_path(const std::string& name) {
  return (std::filesystem::path(JOINTLOAD_SOURCE_DIR) / "data" / "subjects" / name).string();
}

// Statics of the split checked with 3-D vectors in the tibia's canonical axes (+1 posterior,
// +2 superior, +3 lateral), not with the split's formula: two forces -C_i e2 at the contacts
// (a_i e3 from the point where the model's force acts) must sum to the axial force and have the
// model's moment about that point, T_1 e1 = -valgus e1. Returns the worst residual / scale.
double worst_statics_residual(const NumericTable& loads, double reference_ml_m) {
  const std::vector<double> axial = loads.column("tf_axial_N");
  const std::vector<double> valgus = loads.column("tf_torque_valgus_Nm");
  const std::vector<double> medial = loads.column("tf_medial_N");
  const std::vector<double> lateral = loads.column("tf_lateral_N");
  const std::vector<double> medial_ml = loads.column("contact_medial_ml_mm");
  const std::vector<double> lateral_ml = loads.column("contact_lateral_ml_mm");
  const std::vector<double> lift_off = loads.column("tf_lift_off");
  double worst = 0.0;
  for (std::size_t f = 0; f < axial.size(); ++f) {
    const Eigen::Vector3d e2 = Eigen::Vector3d::UnitY(), e3 = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d r_m = (medial_ml[f] * 1e-3 - reference_ml_m) * e3;
    const Eigen::Vector3d r_l = (lateral_ml[f] * 1e-3 - reference_ml_m) * e3;
    const Eigen::Vector3d f_m = -medial[f] * e2, f_l = -lateral[f] * e2;
    const Eigen::Vector3d force = f_m + f_l;
    const Eigen::Vector3d moment = r_m.cross(f_m) + r_l.cross(f_l);
    const Eigen::Vector3d model_force = -axial[f] * e2;
    const Eigen::Vector3d model_moment = -valgus[f] * Eigen::Vector3d::UnitX();
    const double scale = std::abs(axial[f]) + std::abs(medial[f]) + std::abs(lateral[f]);
    worst = std::max(worst, (force - model_force).norm() / scale);
    worst = std::max(worst, (moment - model_moment).norm() / (scale * 0.04));
    EXPECT_EQ(lift_off[f], (medial[f] < 0 ? 1 : 0) + (lateral[f] < 0 ? 2 : 0)) << "row " << f;
  }
  return worst;
}

TEST(CompartmentSplit, SharesAxialForceAndValgusTorqueByStatics) {
  for (const char* name : {"sample_normal.yaml", "sample_tka.yaml"}) {
    const LoadedSubject s = load_subject(subject_path(name));
    ASSERT_FALSE(s.kinematics.has_contact_ml());
    InverseRunOptions options;
    options.frames = 41;
    const InverseRun run = run_inverse(s.subject, s.kinematics, options);
    const NumericTable loads = run.result.table();
    // Without registration ML channels: 40 mm apart about the plateau midpoint (parameters).
    EXPECT_DOUBLE_EQ(loads.column("contact_medial_ml_mm")[0], -20.0);
    EXPECT_DOUBLE_EQ(loads.column("contact_lateral_ml_mm")[0], 20.0);
    const double worst = worst_statics_residual(loads, 0.0);
    EXPECT_LT(worst, 1e-12) << name;
    std::cout << name << ": worst statics residual " << worst << '\n';
  }
}

// The sample registration with contact_medial_ml_mm / contact_lateral_ml_mm columns added
// (image frame, like femur_pos_z_mm): the split uses the fitted channels, mirrored.
TEST(CompartmentSplit, UsesRegistrationContactPositionsWhenGiven) {
  const LoadedSubject base = load_subject(subject_path("sample_normal.yaml"));
  const Table table = read_csv(base.subject.registration_path);
  const Mirror mirror = mirror_for(base.subject.side, base.subject.facing);
  std::ostringstream csv;
  for (std::size_t c = 0; c < table.columns.size(); ++c) csv << (c ? "," : "") << table.columns[c];
  csv << ",contact_medial_ml_mm,contact_lateral_ml_mm\n";
  const int flexion = static_cast<int>(
      std::find(table.columns.begin(), table.columns.end(), "flexion_deg") - table.columns.begin());
  // Canonical (+ lateral) positions: medial -24 + 0.05 b, lateral 17 (linear, fitted exactly).
  auto medial_at = [](double b) { return -24.0 + 0.05 * b; };
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      csv << (c ? "," : "") << format_number(table.number(r, static_cast<int>(c)));
    const double b = table.number(r, flexion);
    csv << ',' << format_number(mirror.component_sign(2) * medial_at(b)) << ','
        << format_number(mirror.component_sign(2) * 17.0) << '\n';
  }
  const kin::RegistrationTable with_ml =
      kin::registration_from_table(parse_csv(csv.str(), "with_ml.csv"));
  const kin::FittedKinematics kinematics =
      kin::FittedKinematics::from_registration(with_ml, base.subject.max_flexion_deg);
  ASSERT_TRUE(kinematics.has_contact_ml());
  InverseRunOptions options;
  options.frames = 31;
  const NumericTable loads = run_inverse(base.subject, kinematics, options).result.table();
  const std::vector<double> flex = loads.column("flexion_deg");
  const std::vector<double> medial_ml = loads.column("contact_medial_ml_mm");
  const std::vector<double> lateral_ml = loads.column("contact_lateral_ml_mm");
  for (std::size_t f = 0; f < flex.size(); ++f) {
    EXPECT_NEAR(medial_ml[f], medial_at(flex[f]), 1e-9) << "row " << f;
    EXPECT_NEAR(lateral_ml[f], 17.0, 1e-9) << "row " << f;
  }
  EXPECT_LT(worst_statics_residual(loads, 0.0), 1e-12);
  // The split differs from the symmetric 40 mm one.
  const NumericTable symmetric = run_inverse(base.subject, base.kinematics, options).result.table();
  EXPECT_GT(std::abs(symmetric.column("tf_medial_N")[15] - loads.column("tf_medial_N")[15]), 1.0);
}

TEST(CompartmentSplit, ClosedFormAndLiftOff) {
  // Symmetric contacts 40 mm apart: C_m = C/2 + valgus/d with valgus = -s T_1.
  const CompartmentLoads even = split_compartments(1000.0, -10.0, 1.0, -0.02, 0.02);
  EXPECT_NEAR(even.medial, 500.0 + 10.0 / 0.04, 1e-12);
  EXPECT_NEAR(even.lateral, 500.0 - 10.0 / 0.04, 1e-12);
  EXPECT_EQ(lift_off_code(even), 0);
  // A valgus torque beyond C d / 2 lifts the lateral contact off; the opposite the medial.
  EXPECT_EQ(lift_off_code(split_compartments(1000.0, -25.0, 1.0, -0.02, 0.02)), 2);
  EXPECT_EQ(lift_off_code(split_compartments(1000.0, 25.0, 1.0, -0.02, 0.02)), 1);
  EXPECT_EQ(lift_off_code(split_compartments(-10.0, 0.0, 1.0, -0.02, 0.02)), 3);
  // A tibia whose 3 axis points medial (ISB left leg) mirrors the torque's effect.
  const CompartmentLoads mirrored = split_compartments(1000.0, 10.0, -1.0, -0.02, 0.02);
  EXPECT_NEAR(mirrored.medial, even.medial, 1e-12);
}

TEST(CompartmentSplit, LiftOffIsWarnedWithItsRange) {
  // Contacts 2 mm apart cannot balance the valgus torque of a deep bend: one side pulls.
  const LoadedSubject s = load_subject(subject_path("sample_normal.yaml"));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("jointload_split_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path parameters = dir / "narrow.yaml";
  std::ofstream(parameters) << "intercondylar_distance_m: 0.002\n";
  kin::Subject narrow = s.subject;
  narrow.parameters_path = parameters.string();
  InverseRunOptions options;
  options.frames = 41;
  const InverseRun run = run_inverse(narrow, s.kinematics, options);
  const std::vector<double> code = run.result.column("tf_lift_off");
  int lifted = 0;
  for (double c : code) lifted += c != 0.0;
  ASSERT_GT(lifted, 0);
  bool warned = false;
  for (const std::string& w : lift_off_warnings(run.result, "flexion_deg"))
    warned = warned || w.find("compartment lift-off: the ") != std::string::npos;
  EXPECT_TRUE(warned);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jointload::lowerlimb
