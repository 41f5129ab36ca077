#include "lowerlimb/forward_knee3d_engin.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"

namespace jointload::lowerlimb {
namespace {

constexpr double kCm = 0.01;
constexpr std::array<const char*, 15> kCoefficientColumns = {"a00", "a01", "a02", "a03", "a04",
                                                             "a10", "a11", "a12", "a13", "a20",
                                                             "a21", "a22", "a30", "a31", "a40"};

forces::PolynomialSurface read_surface(const Table& table, const std::string& name,
                                       double outward) {
  const int surface = table.require_column("surface");
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.text(r, surface) != name) continue;
    std::vector<double> a;
    for (const char* column : kCoefficientColumns)
      a.push_back(table.number(r, table.require_column(column)));
    return forces::polynomial_surface(a, 1, 0, 2, outward, kCm, table.source + ": " + name);
  }
  throw InputError(table.source + ": no surface '" + name + "'");
}

// (x, y, z) = (-Y, -Z, -X): Outten's (lateral, anterior, superior) of a right knee onto Engin's
// (posterior, distal, medial) of the left knee of the fits.
Eigen::Vector3d outten_to_engin(const Eigen::Vector3d& raw) {
  return Eigen::Vector3d(-raw.y(), -raw.z(), -raw.x());
}

}  // namespace

Knee3dModel engin_knee3d(const EnginKnee3dOptions& options) {
  const std::string surfaces =
      options.surfaces_csv.empty()
          ? (data_dir() / "surfaces" / "engin1982_surfaces_3d.csv").string()
          : options.surfaces_csv;
  const std::string ligaments =
      options.ligaments_csv.empty()
          ? (data_dir() / "forward3d" / "outten2005_ligaments.csv").string()
          : options.ligaments_csv;
  Knee3dModel model;
  const Table s = read_csv(surfaces);
  model.femur_surfaces[kMedial] = read_surface(s, "femur_medial", 1.0);
  model.femur_surfaces[kLateral] = read_surface(s, "femur_lateral", 1.0);
  model.tibia_surfaces[kMedial] = read_surface(s, "tibia_medial", -1.0);
  model.tibia_surfaces[kLateral] = read_surface(s, "tibia_lateral", -1.0);
  const double w = options.patch_half_width_m;
  for (auto* set : {&model.femur_surfaces, &model.tibia_surfaces}) {
    for (int c = 0; c < kCondyleCount; ++c) {
      forces::PolynomialSurface& p = (*set)[c];
      p.u_min = -w;
      p.u_max = w;
      p.v_min = c == kMedial ? -0.25 * w : -1.25 * w;
      p.v_max = c == kMedial ? 1.25 * w : 0.25 * w;
    }
  }
  model.tibia_mass_kg = options.tibia_mass_kg;
  model.tibia_inertia_kgm2 =
      Eigen::Vector3d(options.tibia_transverse_inertia_kgm2, options.tibia_axial_inertia_kgm2,
                      options.tibia_transverse_inertia_kgm2)
          .asDiagonal();

  const Knee3dPose reference = engin_reference_pose(model, options);
  Eigen::Vector3d joint_femur = Eigen::Vector3d::Zero(), joint_tibia = Eigen::Vector3d::Zero();
  for (int c = 0; c < kCondyleCount; ++c) {
    const Eigen::Vector4d& p = reference.patch[c];
    const forces::HeightValue<double> f = forces::evaluate(model.femur_surfaces[c], p[0], p[1]);
    const forces::HeightValue<double> g = forces::evaluate(model.tibia_surfaces[c], p[2], p[3]);
    joint_femur += 0.5 * Eigen::Vector3d(p[0], f.f, p[1]);
    joint_tibia += 0.5 * Eigen::Vector3d(p[2], g.f, p[3]);
  }
  const Eigen::Vector3d knee_centre =
      joint_femur - options.knee_centre_above_joint_line_m * Eigen::Vector3d::UnitY();

  const Table l = read_csv(ligaments);
  const int name = l.require_column("ligament");
  double plateau_z = 0.0;
  int cruciates = 0;
  for (std::size_t r = 0; r < l.rows(); ++r) {
    const std::string& n = l.text(r, name);
    if (n.rfind("ACL", 0) == 0 || n.rfind("PCL", 0) == 0) {
      plateau_z += l.number(r, l.require_column("tib_z_cm"));
      ++cruciates;
    }
  }
  if (cruciates == 0) throw InputError(ligaments + ": no ACL or PCL bundle to find the plateau");
  plateau_z /= cruciates;
  for (std::size_t r = 0; r < l.rows(); ++r) {
    const auto cm = [&](const char* column) { return l.number(r, l.require_column(column)) * kCm; };
    Knee3dLigament b;
    b.name = l.text(r, name);
    b.femur_origin = knee_centre + outten_to_engin(Eigen::Vector3d(cm("fem_x_cm"), cm("fem_y_cm"),
                                                                   cm("fem_z_cm")));
    b.tibia_insertion =
        joint_tibia + outten_to_engin(Eigen::Vector3d(cm("tib_x_cm"), cm("tib_y_cm"),
                                                      cm("tib_z_cm") - plateau_z * kCm));
    b.extension_ratio = l.number(r, l.require_column("extension_ratio"));
    const double k = l.number(r, l.require_column("k_N"));
    if (!(b.extension_ratio > 0.0) || !(k >= 0.0))
      throw InputError(ligaments + ":" + std::to_string(l.line_numbers[r]) + ": bundle '" + b.name +
                       "': extension_ratio must be positive and k_N non-negative");
    b.law = forces::outten_law(k, 1.0, options.ligament_damping_N_s_per_m);
    model.ligaments.push_back(b);
  }
  set_reference_lengths(model, LigamentReference::ExtensionRatio, reference.q, reference.q);
  return model;
}

Knee3dPose engin_reference_pose(const Knee3dModel& model, const EnginKnee3dOptions& options) {
  Knee3dPose guess;
  // Tibial centre of mass about 41 cm down the femoral axis; contacts at the fits' stationary
  // points (femoral condyles' distal-most points, the medial plateau's deepest and the lateral
  // plateau's highest point).
  guess.q[1] = 0.41;
  guess.patch[kMedial] = Eigen::Vector4d(-0.0051, 0.0148, -0.0163, 0.0234);
  guess.patch[kLateral] = Eigen::Vector4d(-0.0164, -0.0193, -0.0055, -0.0314);
  Knee3dStartSpec spec;
  spec.pin_tibia_x = true;
  spec.tibia_x_m = options.reference_tibia_x_m;
  return solve_contact_pose(model, spec, guess, "Engin 3-D knee reference pose (full extension)");
}

void set_reference_lengths(Knee3dModel& model, LigamentReference reference,
                           const Eigen::Matrix<double, 6, 1>& start_q,
                           const Eigen::Matrix<double, 6, 1>& reference_q) {
  const std::vector<double> at_start = ligament_lengths(model, start_q);
  const std::vector<double> at_reference = ligament_lengths(model, reference_q);
  for (std::size_t i = 0; i < model.ligaments.size(); ++i) {
    Knee3dLigament& b = model.ligaments[i];
    b.law.reference_length_m = reference == LigamentReference::StartPose
                                   ? at_start[i]
                                   : at_reference[i] / b.extension_ratio;
  }
}

}  // namespace jointload::lowerlimb
