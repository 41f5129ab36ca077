#include "lowerlimb/forward_case.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/yaml_file.hpp"

namespace jointload::lowerlimb {
namespace {

// Field access with messages "FILE:LINE: 'a.b': ...".
class CaseReader {
 public:
  explicit CaseReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    const long line = node.IsDefined() ? static_cast<long>(node.Mark().line) + 1 : 0;
    throw InputError(location(file_, line > 0 ? line : 0, field) + what);
  }

  YAML::Node map(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    if (!node.IsMap()) fail(node, field, "expected a mapping");
    return node;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    return number(node, field);
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, field, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(node, field, "expected a finite number");
    return value;
  }

  int integer(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    if (!node.IsScalar()) fail(node, field, "expected an integer");
    try {
      return node.as<int>();
    } catch (const YAML::Exception&) {
      fail(node, field, "expected an integer, got '" + node.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& parent, const std::string& key,
                   const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    if (!node.IsScalar()) fail(node, field, "expected text");
    return node.Scalar();
  }

  Polynomial polynomial(const YAML::Node& parent, const std::string& key,
                        const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    if (!node.IsSequence() || node.size() < 2 ||
        node.size() > static_cast<std::size_t>(Polynomial::kMaxDegree + 1))
      fail(node, field,
           "expected a list of 2 to " + std::to_string(Polynomial::kMaxDegree + 1) +
               " coefficients (x^0 first)");
    Polynomial polynomial;
    polynomial.degree = static_cast<int>(node.size()) - 1;
    for (std::size_t i = 0; i < node.size(); ++i)
      polynomial.c[i] = number(node[i], field + "[" + std::to_string(i) + "]");
    return polynomial;
  }

  Eigen::Vector2d point(const YAML::Node& parent, const std::string& key,
                        const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, field, "missing field");
    if (!node.IsSequence() || node.size() != 2) fail(node, field, "expected [x, y] in metres");
    return Eigen::Vector2d(number(node[0], field + "[0]"), number(node[1], field + "[1]"));
  }

 private:
  std::string file_;
};

}  // namespace

ForwardCase read_forward_case(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const CaseReader in(path);
  if (!root.IsMap()) in.fail(root, "", "expected a mapping at the top level");
  ForwardCase out;
  out.source = path;

  const YAML::Node model = in.map(root, "model", "model");
  out.model.femur_profile = in.polynomial(model, "femur_profile", "model.femur_profile");
  out.model.tibia_profile = in.polynomial(model, "tibia_profile", "model.tibia_profile");
  out.model.tibia_mass_kg = in.number(model, "tibia_mass_kg", "model.tibia_mass_kg");
  out.model.tibia_inertia_kgm2 = in.number(model, "tibia_inertia_kgm2", "model.tibia_inertia_kgm2");
  const YAML::Node ligaments = in.map(model, "ligaments", "model.ligaments");
  if (ligaments.size() != kLigamentCount)
    in.fail(ligaments, "model.ligaments", "expected exactly the four springs MC, LC, AC, PC");
  // Optional: the cruciates' stiffness from Table 8 by one of the two labellings (see
  // CruciateStiffness); the AC and PC entries then carry no stiffness of their own.
  std::optional<CruciateStiffness> cruciates;
  if (model["cruciate_stiffness"]) {
    const std::string by = in.text(model, "cruciate_stiffness", "model.cruciate_stiffness");
    if (by == "table10_labels")
      cruciates = CruciateStiffness::Table10Labels;
    else if (by == "listing_labels")
      cruciates = CruciateStiffness::ListingLabels;
    else
      in.fail(model["cruciate_stiffness"], "model.cruciate_stiffness",
              "expected table10_labels or listing_labels, got '" + by + "'");
  }
  for (int j = 0; j < kLigamentCount; ++j) {
    const std::string name = kLigamentNames[j];
    const std::string field = "model.ligaments." + name;
    const YAML::Node spring = in.map(ligaments, name, field);
    LigamentSpring& s = out.model.ligaments[j];
    s.tibia_insertion = in.point(spring, "tibia", field + ".tibia");
    s.femur_origin = in.point(spring, "femur", field + ".femur");
    const bool cruciate = j == kAC || j == kPC;
    if (cruciate && cruciates) {
      if (spring["stiffness_N_per_m2"])
        in.fail(spring["stiffness_N_per_m2"], field + ".stiffness_N_per_m2",
                "given twice: model.cruciate_stiffness already sets it (remove one)");
      s.stiffness_N_per_m2 = cruciate_stiffness(*cruciates, static_cast<Ligament>(j));
      continue;
    }
    s.stiffness_N_per_m2 = in.number(spring, "stiffness_N_per_m2", field + ".stiffness_N_per_m2");
    if (!(s.stiffness_N_per_m2 >= 0.0))
      in.fail(spring["stiffness_N_per_m2"], field + ".stiffness_N_per_m2", "must be >= 0");
  }
  if (!(out.model.tibia_mass_kg > 0.0))
    in.fail(model["tibia_mass_kg"], "model.tibia_mass_kg", "must be > 0");
  if (!(out.model.tibia_inertia_kgm2 > 0.0))
    in.fail(model["tibia_inertia_kgm2"], "model.tibia_inertia_kgm2", "must be > 0");

  const YAML::Node contact0 = in.map(root, "initial_contact", "initial_contact");
  out.initial_xc_m = in.number(contact0, "femur_x_m", "initial_contact.femur_x_m");
  out.initial_xpc_m = in.number(contact0, "tibia_x_m", "initial_contact.tibia_x_m");

  const YAML::Node load = in.map(root, "load", "load");
  const std::string shape = in.text(load, "shape", "load.shape");
  if (shape == "rect")
    out.pulse.shape = PulseShape::Rectangular;
  else if (shape == "sine")
    out.pulse.shape = PulseShape::DecayingSine;
  else
    in.fail(load["shape"], "load.shape", "expected rect or sine, got '" + shape + "'");
  out.pulse.amplitude_N = in.number(load, "amplitude_N", "load.amplitude_N");
  out.pulse.duration_s = in.number(load, "duration_s", "load.duration_s");
  if (!(out.pulse.duration_s > 0.0)) in.fail(load["duration_s"], "load.duration_s", "must be > 0");
  out.pulse.moment_Nm = load["moment_Nm"] ? in.number(load, "moment_Nm", "load.moment_Nm") : 0.0;

  const std::string contact = in.text(root, "contact", "contact");
  if (contact == "bilateral")
    out.unilateral_contact = false;
  else if (contact == "unilateral")
    out.unilateral_contact = true;
  else if (contact == "separating")
    out.unilateral_contact = out.separation = true;
  else
    in.fail(root["contact"], "contact",
            "expected bilateral, unilateral or separating, got '" + contact + "'");
  if (const YAML::Node impact = root["impact"]) {  // optional; read whatever the contact mode
    if (!impact.IsMap()) in.fail(impact, "impact", "expected a mapping");
    ImpactModel& law = out.impact;
    if (impact["law"]) {
      const std::string name = in.text(impact, "law", "impact.law");
      if (name == "restitution")
        law.law = ImpactLaw::Restitution;
      else if (name == "hunt_crossley")
        law.law = ImpactLaw::HuntCrossley;
      else
        in.fail(impact["law"], "impact.law",
                "expected restitution or hunt_crossley, got '" + name + "'");
    }
    if (impact["restitution"]) {
      law.restitution = in.number(impact, "restitution", "impact.restitution");
      if (!(law.restitution >= 0.0 && law.restitution <= 1.0))
        in.fail(impact["restitution"], "impact.restitution", "must be in [0, 1]");
    }
    if (impact["hunt_crossley_alpha_s_per_m"]) {
      law.hunt_crossley_alpha_s_per_m =
          in.number(impact, "hunt_crossley_alpha_s_per_m", "impact.hunt_crossley_alpha_s_per_m");
      if (!(law.hunt_crossley_alpha_s_per_m >= 0.0))
        in.fail(impact["hunt_crossley_alpha_s_per_m"], "impact.hunt_crossley_alpha_s_per_m",
                "must be >= 0");
    }
    if (impact["capture_speed_m_per_s"]) {
      law.capture_speed_m_per_s =
          in.number(impact, "capture_speed_m_per_s", "impact.capture_speed_m_per_s");
      if (!(law.capture_speed_m_per_s > 0.0))
        in.fail(impact["capture_speed_m_per_s"], "impact.capture_speed_m_per_s", "must be > 0");
    }
  }

  const YAML::Node solver = in.map(root, "solver", "solver");
  out.dt_s = in.number(solver, "dt_s", "solver.dt_s");
  if (!(out.dt_s > 0.0)) in.fail(solver["dt_s"], "solver.dt_s", "must be > 0");
  out.newton.increment_tolerance = in.number(solver, "tolerance", "solver.tolerance");
  if (!(out.newton.increment_tolerance > 0.0))
    in.fail(solver["tolerance"], "solver.tolerance", "must be > 0");
  if (solver["residual_tolerance"]) {
    out.newton.residual_tolerance =
        in.number(solver, "residual_tolerance", "solver.residual_tolerance");
    if (!(out.newton.residual_tolerance > 0.0))
      in.fail(solver["residual_tolerance"], "solver.residual_tolerance", "must be > 0");
  }
  out.newton.max_iterations = in.integer(solver, "max_iterations", "solver.max_iterations");
  if (out.newton.max_iterations < 1)
    in.fail(solver["max_iterations"], "solver.max_iterations", "must be >= 1");
  if (solver["max_halvings"]) {
    out.newton.max_halvings = in.integer(solver, "max_halvings", "solver.max_halvings");
    if (out.newton.max_halvings < 0 || out.newton.max_halvings > 30)
      in.fail(solver["max_halvings"], "solver.max_halvings", "must be in 0..30");
  }

  // Integrator (numerics/newmark.hpp): newmark (the report's trapezoidal rule, default),
  // generalized_alpha (solver.rho_infinity) or hht (solver.hht_alpha), with the same tolerances.
  if (solver["integrator"]) {
    const std::string integrator = in.text(solver, "integrator", "solver.integrator");
    if (integrator == "newmark") {
      out.integrator = Integrator::Newmark;
    } else if (integrator == "generalized_alpha") {
      out.integrator = Integrator::GeneralizedAlpha;
      out.rho_infinity = in.number(solver, "rho_infinity", "solver.rho_infinity");
      if (!(out.rho_infinity >= 0.0 && out.rho_infinity <= 1.0))
        in.fail(solver["rho_infinity"], "solver.rho_infinity", "must be in [0, 1]");
      out.newton = numerics::generalized_alpha(out.rho_infinity, out.newton);
    } else if (integrator == "hht") {
      out.integrator = Integrator::Hht;
      out.hht_alpha = in.number(solver, "hht_alpha", "solver.hht_alpha");
      if (!(out.hht_alpha >= 0.0 && out.hht_alpha <= 1.0 / 3.0))
        in.fail(solver["hht_alpha"], "solver.hht_alpha", "must be in [0, 1/3]");
      out.newton = numerics::hht_alpha(out.hht_alpha, out.newton);
    } else {
      in.fail(solver["integrator"], "solver.integrator",
              "expected newmark, generalized_alpha or hht, got '" + integrator + "'");
    }
  }

  const YAML::Node stop = in.map(root, "stop", "stop");
  const std::string rule = in.text(stop, "rule", "stop.rule");
  if (rule == "turning_point")
    out.stop_rule = StopRule::TurningPoint;
  else if (rule == "end_time")
    out.stop_rule = StopRule::EndTime;
  else
    in.fail(stop["rule"], "stop.rule", "expected turning_point or end_time, got '" + rule + "'");
  out.turning_point_after_s =
      in.number(stop, "turning_point_after_s", "stop.turning_point_after_s");
  out.end_time_s = in.number(stop, "end_time_s", "stop.end_time_s");
  if (stop["hyperextension_limit_deg"] && !stop["hyperextension_limit_deg"].IsNull())
    out.hyperextension_limit_deg =
        in.number(stop, "hyperextension_limit_deg", "stop.hyperextension_limit_deg");
  validate(out);
  return out;
}

void validate(const ForwardCase& c) {
  const auto bad = [&](const std::string& field, const std::string& what) {
    throw InputError(location(c.source, 0, field) + what);
  };
  if (!(c.dt_s > 0.0)) bad("solver.dt_s", "must be > 0");
  if (!(c.end_time_s > 0.0)) bad("stop.end_time_s", "must be > 0");
  if (c.end_time_s / c.dt_s > 5e7) bad("solver.dt_s", "more than 5e7 steps to stop.end_time_s");
  if (!(c.pulse.duration_s > 0.0)) bad("load.duration_s", "must be > 0");
  if (!(c.newton.increment_tolerance > 0.0)) bad("solver.tolerance", "must be > 0");
  if (c.newton.max_iterations < 1) bad("solver.max_iterations", "must be >= 1");
  if (!(c.model.tibia_mass_kg > 0.0)) bad("model.tibia_mass_kg", "must be > 0");
  if (!(c.model.tibia_inertia_kgm2 > 0.0)) bad("model.tibia_inertia_kgm2", "must be > 0");
  if (c.separation && !c.unilateral_contact) bad("contact", "separation needs unilateral contact");
  if (!(c.impact.restitution >= 0.0 && c.impact.restitution <= 1.0))
    bad("impact.restitution", "must be in [0, 1]");
  if (!(c.impact.hunt_crossley_alpha_s_per_m >= 0.0))
    bad("impact.hunt_crossley_alpha_s_per_m", "must be >= 0");
  if (!(c.impact.capture_speed_m_per_s > 0.0)) bad("impact.capture_speed_m_per_s", "must be > 0");
}

std::string default_forward_case_path() {
  return (data_dir() / "forward" / "default_case.yaml").string();
}

}  // namespace jointload::lowerlimb
