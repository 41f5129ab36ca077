#include "lowerlimb/forward_knee3d_case.hpp"

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/yaml_reader.hpp"

namespace jointload::lowerlimb {
namespace {

YamlNode map_child(const YamlNode& parent, const std::string& key) {
  const YamlNode node = parent.child(key);
  if (!node.is_map()) node.fail("expected a mapping");
  return node;
}

// A path in the case: absolute, or relative to the case file's folder, or (when no such file
// exists there) to the bundled data folder.
std::string data_path(const YamlNode& node, const std::string& case_path) {
  const std::filesystem::path given = node.text();
  if (given.is_absolute()) return given.string();
  const std::filesystem::path beside = std::filesystem::path(case_path).parent_path() / given;
  if (std::filesystem::exists(beside)) return beside.string();
  return (data_dir() / given).string();
}

}  // namespace

Knee3dCase read_forward3d_case(const std::string& path) {
  const YamlDocument doc = YamlDocument::load(path);
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("expected a mapping at the top level");
  Knee3dCase out;
  out.source = path;

  const YamlNode model = map_child(root, "model");
  EnginKnee3dOptions options;
  options.surfaces_csv = data_path(model.child("surfaces"), path);
  options.ligaments_csv = data_path(model.child("ligaments"), path);
  options.tibia_mass_kg = model.positive("tibia_mass_kg");
  options.tibia_transverse_inertia_kgm2 = model.positive("tibia_transverse_inertia_kgm2");
  options.tibia_axial_inertia_kgm2 = model.positive("tibia_axial_inertia_kgm2");
  options.knee_centre_above_joint_line_m = model.number("knee_centre_above_joint_line_m");
  options.reference_tibia_x_m = model.number("reference_tibia_x_m");
  options.patch_half_width_m = model.positive("patch_half_width_m");
  if (const auto c = model.optional("ligament_damping_N_s_per_m"))
    options.ligament_damping_N_s_per_m = c->non_negative();
  out.ligament_reference = model.choice<LigamentReference>(
      "ligament_reference", {{"start_pose", LigamentReference::StartPose},
                             {"extension_ratio", LigamentReference::ExtensionRatio}});

  const YamlNode start = map_child(root, "start");
  out.start.flexion_deg = start.number("flexion_deg");
  out.start.internal_rotation_deg = start.number("internal_rotation_deg");
  out.start.tibia_z_m = start.number("tibia_z_m");
  out.start.tibia_contact_x_m = start.number("tibia_contact_x_m");

  const YamlNode load = map_child(root, "load");
  out.pulse.shape.shape = load.choice<PulseShape>(
      "shape", {{"rect", PulseShape::Rectangular}, {"sine", PulseShape::DecayingSine}});
  out.pulse.shape.duration_s = load.positive("duration_s");
  // Anterior force along -x', varus torque about +x', internal-rotation torque about +y' (the
  // anatomical signs of forward_knee3d_model.hpp for Engin's knee).
  out.pulse.force_N = Eigen::Vector3d(-load.number("anterior_N"), 0.0, 0.0);
  out.pulse.torque_Nm =
      Eigen::Vector3d(load.number("varus_Nm"), load.number("internal_rotation_Nm"), 0.0);

  enum class Contact { Bilateral, Unilateral };
  out.unilateral_contact =
      root.choice<Contact>("contact", {{"bilateral", Contact::Bilateral},
                                       {"unilateral", Contact::Unilateral}}) == Contact::Unilateral;

  const YamlNode solver = map_child(root, "solver");
  out.dt_s = solver.positive("dt_s");
  out.newton.increment_tolerance = solver.positive("tolerance");
  out.newton.residual_tolerance = solver.positive("residual_tolerance");
  const YamlNode iterations = solver.child("max_iterations");
  const long max_iterations = iterations.integer();
  if (max_iterations < 1 || max_iterations > 1000000) iterations.fail("must be in 1..1000000");
  out.newton.max_iterations = static_cast<int>(max_iterations);
  const YamlNode halvings = solver.child("max_halvings");
  const long h = halvings.integer();
  if (h < 0 || h > 30) halvings.fail("must be in 0..30");
  out.newton.max_halvings = static_cast<int>(h);
  out.integrator = solver.choice<Integrator>(
      "integrator",
      {{"newmark", Integrator::Newmark}, {"generalized_alpha", Integrator::GeneralizedAlpha}});
  if (const auto rho = solver.optional("rho_infinity")) {
    out.rho_infinity = rho->number();
    if (!(out.rho_infinity >= 0.0 && out.rho_infinity <= 1.0)) rho->fail("must be in [0, 1]");
  }
  if (out.integrator == Integrator::GeneralizedAlpha) {
    solver.child("rho_infinity");  // required: "missing" names it
    out.newton = numerics::generalized_alpha(out.rho_infinity, out.newton);
  }

  const YamlNode stop = map_child(root, "stop");
  out.stop_rule = stop.choice<StopRule>(
      "rule", {{"turning_point", StopRule::TurningPoint}, {"end_time", StopRule::EndTime}});
  out.turning_point_after_s = stop.number("turning_point_after_s");
  out.end_time_s = stop.positive("end_time_s");
  doc.check_unknown_keys();

  out.model = engin_knee3d(options);
  out.reference_pose = engin_reference_pose(out.model, options);
  out.start_guess = out.reference_pose;
  validate(out);
  return out;
}

void validate(const Knee3dCase& c) {
  const auto bad = [&](const std::string& field, const std::string& what) {
    throw InputError(location(c.source, 0, field) + what);
  };
  if (!(c.dt_s > 0.0) || !std::isfinite(c.dt_s)) bad("solver.dt_s", "must be a finite time > 0");
  if (!(c.end_time_s > 0.0) || !std::isfinite(c.end_time_s))
    bad("stop.end_time_s", "must be a finite time > 0");
  if (!(c.dt_s < c.end_time_s))
    bad("solver.dt_s", "must be below stop.end_time_s (" + format_number(c.end_time_s) + " s)");
  if (!(c.dt_s <= c.pulse.shape.duration_s))
    bad("solver.dt_s", "must not exceed the pulse duration load.duration_s (" +
                           format_number(c.pulse.shape.duration_s) + " s)");
  if (c.end_time_s / c.dt_s > 5e7) bad("solver.dt_s", "more than 5e7 steps to stop.end_time_s");
  if (!c.pulse.force_N.allFinite() || !c.pulse.torque_Nm.allFinite())
    bad("load", "force and torque amplitudes must be finite");
  if (!(c.model.tibia_mass_kg > 0.0)) bad("model.tibia_mass_kg", "must be > 0");
  if (!(std::abs(c.start.flexion_deg) < 90.0)) bad("start.flexion_deg", "must be within +-90 deg");
}

std::string default_forward3d_case_path() {
  return (data_dir() / "forward3d" / "default_case.yaml").string();
}

}  // namespace jointload::lowerlimb
