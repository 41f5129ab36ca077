#include "lowerlimb/forward_case.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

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
  // Optional: the cruciates' stiffness from Table 8 by one of the two labellings (see
  // CruciateStiffness); the AC and PC entries then carry no stiffness of their own.
  std::optional<CruciateStiffness> cruciates;
  if (model.optional("cruciate_stiffness"))
    cruciates = model.choice<CruciateStiffness>(
        "cruciate_stiffness", {{"table10_labels", CruciateStiffness::Table10Labels},
                               {"listing_labels", CruciateStiffness::ListingLabels}});
  for (int j = 0; j < kLigamentCount; ++j) {
    const YamlNode spring = map_child(ligaments, kLigamentNames[j]);
    LigamentSpring& s = out.model.ligaments[j];
    s.tibia_insertion = read_point(spring.child("tibia"));
    s.femur_origin = read_point(spring.child("femur"));
    if (const auto strain = spring.optional("initial_strain")) {
      s.initial_strain = strain->number();
      if (!(s.initial_strain > -0.5 && s.initial_strain < 0.5))
        strain->fail("must be a strain in (-0.5, 0.5) (0.03 = 3 %)");
    }
    if ((j == kAC || j == kPC) && cruciates) {
      if (const auto given = spring.optional("stiffness_N_per_m2"))
        given->fail("given twice: model.cruciate_stiffness already sets it (remove one)");
      s.stiffness_N_per_m2 = cruciate_stiffness(*cruciates, static_cast<Ligament>(j));
      continue;
    }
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

  enum class Contact { Bilateral, Unilateral, Separating };
  const Contact contact = root.choice<Contact>("contact", {{"bilateral", Contact::Bilateral},
                                                           {"unilateral", Contact::Unilateral},
                                                           {"separating", Contact::Separating}});
  out.unilateral_contact = contact != Contact::Bilateral;
  out.separation = contact == Contact::Separating;
  if (const auto impact = root.optional("impact")) {  // optional; read whatever the contact mode
    if (!impact->is_map()) impact->fail("expected a mapping");
    ImpactModel& law = out.impact;
    if (impact->optional("law"))
      law.law = impact->choice<ImpactLaw>("law", {{"restitution", ImpactLaw::Restitution},
                                                  {"hunt_crossley", ImpactLaw::HuntCrossley}});
    if (const auto e = impact->optional("restitution")) {
      law.restitution = e->number();
      if (!(law.restitution >= 0.0 && law.restitution <= 1.0)) e->fail("must be in [0, 1]");
    }
    if (const auto alpha = impact->optional("hunt_crossley_alpha_s_per_m"))
      law.hunt_crossley_alpha_s_per_m = alpha->non_negative();
    if (const auto capture = impact->optional("capture_speed_m_per_s"))
      law.capture_speed_m_per_s = capture->positive();
  }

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

  // Integrator (numerics/newmark.hpp): newmark (the report's trapezoidal rule, default),
  // generalized_alpha (solver.rho_infinity) or hht (solver.hht_alpha), with the same tolerances.
  // Either parameter may stand beside another integrator (the bundled case keeps rho_infinity).
  if (const auto rho = solver.optional("rho_infinity")) {
    out.rho_infinity = rho->number();
    if (!(out.rho_infinity >= 0.0 && out.rho_infinity <= 1.0)) rho->fail("must be in [0, 1]");
  }
  if (const auto alpha = solver.optional("hht_alpha")) {
    out.hht_alpha = alpha->number();
    if (!(out.hht_alpha >= 0.0 && out.hht_alpha <= 1.0 / 3.0)) alpha->fail("must be in [0, 1/3]");
  }
  if (solver.optional("integrator")) {
    out.integrator = solver.choice<Integrator>("integrator",
                                               {{"newmark", Integrator::Newmark},
                                                {"generalized_alpha", Integrator::GeneralizedAlpha},
                                                {"hht", Integrator::Hht}});
    if (out.integrator == Integrator::GeneralizedAlpha) {
      solver.child("rho_infinity");  // required: "missing" names it
      out.newton = numerics::generalized_alpha(out.rho_infinity, out.newton);
    } else if (out.integrator == Integrator::Hht) {
      solver.child("hht_alpha");
      out.newton = numerics::hht_alpha(out.hht_alpha, out.newton);
    }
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
  if (c.separation && !c.unilateral_contact) bad("contact", "separation needs unilateral contact");
  if (!(c.impact.restitution >= 0.0 && c.impact.restitution <= 1.0))
    bad("impact.restitution", "must be in [0, 1]");
  if (!(c.impact.hunt_crossley_alpha_s_per_m >= 0.0))
    bad("impact.hunt_crossley_alpha_s_per_m", "must be >= 0");
  if (!(c.impact.capture_speed_m_per_s > 0.0)) bad("impact.capture_speed_m_per_s", "must be > 0");
  if (c.end_time_s / c.dt_s > 5e7) bad("solver.dt_s", "more than 5e7 steps to stop.end_time_s");
  if (!(c.pulse.duration_s > 0.0)) bad("load.duration_s", "must be > 0");
  if (!(c.newton.increment_tolerance > 0.0)) bad("solver.tolerance", "must be > 0");
  if (c.newton.max_iterations < 1) bad("solver.max_iterations", "must be >= 1");
  for (int j = 0; j < kLigamentCount; ++j)
    if (!(std::abs(c.model.ligaments[j].initial_strain) < 0.5))
      bad(std::string("model.ligaments.") + kLigamentNames[j] + ".initial_strain",
          "must be a strain in (-0.5, 0.5)");
  if (!(c.model.tibia_mass_kg > 0.0)) bad("model.tibia_mass_kg", "must be > 0");
  if (!(c.model.tibia_inertia_kgm2 > 0.0)) bad("model.tibia_inertia_kgm2", "must be > 0");
}

std::string default_forward_case_path() {
  return (data_dir() / "forward" / "default_case.yaml").string();
}

}  // namespace jointload::lowerlimb
