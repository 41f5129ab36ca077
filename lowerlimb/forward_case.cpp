#include "lowerlimb/forward_case.hpp"

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/yaml_reader.hpp"

namespace jointload::lowerlimb {
namespace {

Polynomial read_polynomial(const YamlNode& node) {
  if (!node.is_sequence() || node.size() < 2 ||
      node.size() > static_cast<std::size_t>(Polynomial::kMaxDegree + 1))
    node.fail("expected a list of 2 to " + std::to_string(Polynomial::kMaxDegree + 1) +
              " coefficients (x^0 first)");
  const std::vector<double> c = node.numbers();
  Polynomial polynomial;
  polynomial.degree = static_cast<int>(c.size()) - 1;
  for (std::size_t i = 0; i < c.size(); ++i) polynomial.c[i] = c[i];
  return polynomial;
}

Eigen::Vector2d read_point(const YamlNode& node) {
  const std::vector<double> p = node.is_sequence() ? node.numbers() : std::vector<double>{};
  if (p.size() != 2) node.fail("expected [x, y] in metres");
  return Eigen::Vector2d(p[0], p[1]);
}

YamlNode map_child(const YamlNode& parent, const std::string& key) {
  const YamlNode node = parent.child(key);
  if (!node.is_map()) node.fail("expected a mapping");
  return node;
}

}  // namespace

// Every key is read through common/yaml_reader.hpp: a misspelt or unknown key ("contakt") is an
// error naming the closest valid one, and a key given twice is an error.
ForwardCase read_forward_case(const std::string& path) {
  const YamlDocument doc = YamlDocument::load(path);
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("expected a mapping at the top level");
  ForwardCase out;
  out.source = path;

  const YamlNode model = map_child(root, "model");
  out.model.femur_profile = read_polynomial(model.child("femur_profile"));
  out.model.tibia_profile = read_polynomial(model.child("tibia_profile"));
  out.model.tibia_mass_kg = model.positive("tibia_mass_kg");
  out.model.tibia_inertia_kgm2 = model.positive("tibia_inertia_kgm2");
  const YamlNode ligaments = map_child(model, "ligaments");
  for (int j = 0; j < kLigamentCount; ++j) {
    const YamlNode spring = map_child(ligaments, kLigamentNames[j]);
    LigamentSpring& s = out.model.ligaments[j];
    s.tibia_insertion = read_point(spring.child("tibia"));
    s.femur_origin = read_point(spring.child("femur"));
    s.stiffness_N_per_m2 = spring.non_negative("stiffness_N_per_m2");
  }

  const YamlNode contact0 = map_child(root, "initial_contact");
  out.initial_xc_m = contact0.number("femur_x_m");
  out.initial_xpc_m = contact0.number("tibia_x_m");

  const YamlNode load = map_child(root, "load");
  out.pulse.shape = load.choice<PulseShape>(
      "shape", {{"rect", PulseShape::Rectangular}, {"sine", PulseShape::DecayingSine}});
  out.pulse.amplitude_N = load.number("amplitude_N");
  out.pulse.duration_s = load.positive("duration_s");
  out.pulse.moment_Nm = load.number_or("moment_Nm", 0.0);

  out.unilateral_contact =
      root.choice<bool>("contact", {{"bilateral", false}, {"unilateral", true}});

  const YamlNode solver = map_child(root, "solver");
  out.dt_s = solver.positive("dt_s");
  out.newton.increment_tolerance = solver.positive("tolerance");
  if (const auto r = solver.optional("residual_tolerance"))
    out.newton.residual_tolerance = r->positive();
  const YamlNode iterations = solver.child("max_iterations");
  const long max_iterations = iterations.integer();
  if (max_iterations < 1 || max_iterations > 1000000) iterations.fail("must be in 1..1000000");
  out.newton.max_iterations = static_cast<int>(max_iterations);
  if (const auto h = solver.optional("max_halvings")) {
    const long halvings = h->integer();
    if (halvings < 0 || halvings > 30) h->fail("must be in 0..30");
    out.newton.max_halvings = static_cast<int>(halvings);
  }

  const YamlNode stop = map_child(root, "stop");
  out.stop_rule = stop.choice<StopRule>(
      "rule", {{"turning_point", StopRule::TurningPoint}, {"end_time", StopRule::EndTime}});
  out.turning_point_after_s = stop.number("turning_point_after_s");
  out.end_time_s = stop.positive("end_time_s");
  if (const auto limit = stop.optional("hyperextension_limit_deg"))
    out.hyperextension_limit_deg = limit->number();
  doc.check_unknown_keys();
  validate(out);
  return out;
}

void validate(const ForwardCase& c) {
  const auto bad = [&](const std::string& field, const std::string& what) {
    throw InputError(location(c.source, 0, field) + what);
  };
  if (!(c.dt_s > 0.0) || !std::isfinite(c.dt_s)) bad("solver.dt_s", "must be a finite time > 0");
  if (!(c.dt_s < c.end_time_s))
    bad("solver.dt_s", "must be below stop.end_time_s (" + format_number(c.end_time_s) +
                           " s), or the run has no step");
  if (!(c.dt_s <= c.pulse.duration_s))
    bad("solver.dt_s", "must not exceed the pulse duration load.duration_s (" +
                           format_number(c.pulse.duration_s) + " s)");
  if (!(c.end_time_s > 0.0) || !std::isfinite(c.end_time_s))
    bad("stop.end_time_s", "must be a finite time > 0");
  if (c.end_time_s / c.dt_s > 5e7) bad("solver.dt_s", "more than 5e7 steps to stop.end_time_s");
  if (!(c.pulse.duration_s > 0.0)) bad("load.duration_s", "must be > 0");
  if (!(c.newton.increment_tolerance > 0.0)) bad("solver.tolerance", "must be > 0");
  if (c.newton.max_iterations < 1) bad("solver.max_iterations", "must be >= 1");
  if (!(c.model.tibia_mass_kg > 0.0)) bad("model.tibia_mass_kg", "must be > 0");
  if (!(c.model.tibia_inertia_kgm2 > 0.0)) bad("model.tibia_inertia_kgm2", "must be > 0");
}

std::string default_forward_case_path() {
  return (data_dir() / "forward" / "default_case.yaml").string();
}

}  // namespace jointload::lowerlimb
