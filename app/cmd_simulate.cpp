// `jointload simulate MODEL.yaml -o OUT`: the forward dynamics of any described model (the
// forward sections of model/forward_compile.hpp) from its initial state: OUT/simulation.csv and
// simulation.sto (coordinates, rates, constraint forces, energies per step), summary.yaml and
// report.md. Everything is computed before any file is written; the files are staged and put in
// place as one set (common/output_folder.hpp), so a failed run leaves no output folder.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "dynamics/simulation.hpp"
#include "model/forward_compile.hpp"
#include "report/report.hpp"

namespace jointload::app {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct SimulateOptions {
  std::string model;
  std::string output;
  std::optional<double> duration, dt, rho_infinity;
  std::string integrator;
  bool quiet = false;
};

// time_s; per coordinate NAME_deg | NAME_m and NAME_rate_deg_s | NAME_rate_m_s; per constraint
// NAME_N (its multiplier: the force along the normal on the constrained body); kinetic_J,
// gravity_J, elastic_J, total_J, work_J, dissipated_J, energy_balance_J (dynamics/simulation.hpp).
NumericTable simulation_table(const model::ForwardDescription& d, const dynamics::Simulation& s) {
  NumericTable t;
  t.columns.push_back("time_s");
  for (const model::ForwardCoordinate& c : d.coordinates)
    t.columns.push_back(c.name + (c.angular ? "_deg" : "_m"));
  for (const model::ForwardCoordinate& c : d.coordinates)
    t.columns.push_back(c.name + (c.angular ? "_rate_deg_s" : "_rate_m_s"));
  for (const dynamics::Constraint& c : d.model.constraints()) t.columns.push_back(c.name + "_N");
  for (const char* name : {"kinetic_J", "gravity_J", "elastic_J", "total_J", "work_J",
                           "dissipated_J", "energy_balance_J"})
    t.columns.push_back(name);
  const dynamics::Energy& start = s.samples.front().energy;
  for (const dynamics::SimulationSample& sample : s.samples) {
    std::vector<double> row{sample.t};
    for (std::size_t i = 0; i < d.coordinates.size(); ++i)
      row.push_back(sample.q[static_cast<Eigen::Index>(i)] *
                    (d.coordinates[i].angular ? kDegPerRad : 1.0));
    for (std::size_t i = 0; i < d.coordinates.size(); ++i)
      row.push_back(sample.qd[static_cast<Eigen::Index>(i)] *
                    (d.coordinates[i].angular ? kDegPerRad : 1.0));
    for (const dynamics::Constraint& c : d.model.constraints())
      row.push_back(sample.algebraic[c.first_algebraic]);
    row.insert(row.end(), {sample.energy.kinetic, sample.energy.gravity, sample.energy.elastic,
                           sample.energy.total(), sample.work_J, sample.dissipated_J,
                           sample.balance_J(start)});
    t.add_row(std::move(row));
  }
  return t;
}

struct Books {
  double max_balance_J = 0.0;
  double energy_scale_J = 0.0;  // the largest kinetic energy or |work| of the run
  double relative() const { return energy_scale_J > 0.0 ? max_balance_J / energy_scale_J : 0.0; }
};
Books books(const dynamics::Simulation& s) {
  Books b;
  const dynamics::Energy& start = s.samples.front().energy;
  for (const dynamics::SimulationSample& sample : s.samples) {
    b.max_balance_J = std::max(b.max_balance_J, std::abs(sample.balance_J(start)));
    b.energy_scale_J = std::max({b.energy_scale_J, sample.energy.kinetic, std::abs(sample.work_J)});
  }
  return b;
}

std::string summary_yaml(const model::ForwardDescription& d, const dynamics::Simulation& s,
                         const Books& b) {
  std::ostringstream y;
  y << "# jointload simulate: " << d.name << ", summary (SI units)\n";
  y << "model: " << d.source << "\n";
  y << "integrator: " << dynamics::to_string(d.simulation.integrator) << "\n";
  if (d.simulation.integrator == dynamics::Integrator::GeneralizedAlpha)
    y << "rho_infinity: " << format_number(d.simulation.rho_infinity) << "\n";
  y << "dt_s: " << format_number(d.simulation.dt_s) << "\n";
  y << "end_time_s: " << format_number(s.samples.back().t) << "\n";
  y << "steps: " << s.samples.size() - 1 << "\n";
  y << "halved_steps: " << s.halved_steps << "\n";
  y << "coordinates: " << d.model.coordinate_count() << "\n";
  y << "constraints: " << d.model.constraint_count() << "\n";
  y << "max_abs_energy_balance_J: " << format_number(b.max_balance_J) << "\n";
  y << "energy_scale_J: " << format_number(b.energy_scale_J) << "\n";
  y << "max_relative_energy_balance: " << format_number(b.relative()) << "\n";
  return y.str();
}

void run(const SimulateOptions& o) {
  OutputFolder folder(o.output);
  folder.protect_input(o.model);
  model::ForwardDescription d = model::compile_forward_model(o.model);
  for (const std::string& file : d.files) folder.protect_input(file);
  dynamics::SimulationSettings& settings = d.simulation;
  for (const auto& [name, value] :
       {std::pair{"--duration", o.duration}, {"--dt", o.dt}, {"--rho-infinity", o.rho_infinity}})
    if (value && !std::isfinite(*value))
      throw InputError(std::string("simulate: ") + name + " must be a finite number");
  if (o.duration) settings.duration_s = *o.duration;
  if (o.dt) settings.dt_s = *o.dt;
  if (o.rho_infinity) settings.rho_infinity = *o.rho_infinity;
  if (o.integrator == "newmark") settings.integrator = dynamics::Integrator::Newmark;
  if (o.integrator == "generalized-alpha")
    settings.integrator = dynamics::Integrator::GeneralizedAlpha;
  try {
    dynamics::validate(settings);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("simulate: ") + e.what() + " (--dt, --duration, --rho-infinity)");
  }
  const dynamics::Simulation s = [&] {
    try {
      return dynamics::simulate(d.model, d.q0, d.qd0, d.algebraic0, settings);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.model + ": " + e.what());
    }
  }();
  if (!s.ok()) throw NumericalError("simulate: " + d.name + ": " + s.failure);
  const NumericTable table = simulation_table(d, s);
  require_finite(table, "simulation");
  const std::filesystem::path& out = folder.staging();
  write_csv_and_sto(out / "simulation.csv", out / "simulation.sto", table,
                    "jointload simulate " + d.name, "time_s", true);
  const Books b = books(s);
  AtomicFile summary(out / "summary.yaml");
  summary.stream() << summary_yaml(d, s, b);
  summary.commit();

  report::RunReport run_report("jointload simulate: " + d.title);
  for (const std::string& file : d.files) run_report.add_input(file, "model");
  run_report.add_parameter("integrator",
                           std::string(dynamics::to_string(settings.integrator)) +
                               (settings.integrator == dynamics::Integrator::GeneralizedAlpha
                                    ? ", rho_inf = " + format_number(settings.rho_infinity)
                                    : std::string(" (trapezoidal, no numerical damping)")));
  run_report.add_parameter("dt_s", format_number(settings.dt_s));
  run_report.add_parameter("duration_s", format_number(settings.duration_s));
  run_report.add_parameter("bodies, coordinates, constraints",
                           std::to_string(d.model.body_count()) + ", " +
                               std::to_string(d.model.coordinate_count()) + ", " +
                               std::to_string(d.model.constraint_count()));
  run_report.add_key_number("steps", static_cast<double>(s.samples.size() - 1), "");
  run_report.add_key_number("largest |energy balance|", b.max_balance_J, "J");
  run_report.add_key_number("the same, relative to the largest kinetic energy or |work|",
                            b.relative(), "", "", 3);
  if (s.halved_steps > 0)
    run_report.add_note(std::to_string(s.halved_steps) + " steps needed step halving to converge.");
  run_report.add_note(
      "Energy balance = total energy - total(0) - work of the applied loads + dissipation of the "
      "coordinate spring-dampers and force elements; the damping of point springs and ligament "
      "bundles is not counted (dynamics/simulation.hpp).");
  run_report.add_output(out / "simulation.csv",
                        "coordinates, rates, constraint forces and energies per step");
  run_report.add_output(out / "simulation.sto", "the same table for OpenSim (angles in degrees)");
  run_report.add_output(out / "summary.yaml", "integrator, steps, energy balance");
  run_report.write(out);
  folder.commit();
  if (!o.quiet)
    std::cout << "jointload simulate: " << d.name << ", " << s.samples.size() - 1 << " steps -> "
              << folder.destination().string() << '\n';
}

void setup(CLI::App& command) {
  auto o = std::make_shared<SimulateOptions>();
  command
      .add_option("model", o->model,
                  "model description with joints (YAML, format jointload-model-1; e.g. "
                  "data/models/double_pendulum.yaml)")
      ->required();
  command
      .add_option("-o,--output", o->output,
                  "output folder: simulation.csv, simulation.sto, summary.yaml, report.md "
                  "(created; an earlier jointload result there is replaced as a whole)")
      ->required();
  command.add_option("--duration", o->duration,
                     "simulated time, s (default: the model's simulation.duration_s, else 1)");
  command.add_option("--dt", o->dt, "time step, s (default: simulation.dt_s, else 0.001)");
  command
      .add_option("--integrator", o->integrator,
                  "newmark (trapezoidal, energy-conserving) | generalized-alpha (damps the "
                  "highest frequencies; default: simulation.integrator, else newmark)")
      ->check(CLI::IsMember({"newmark", "generalized-alpha"}));
  command.add_option("--rho-infinity", o->rho_infinity,
                     "generalized-alpha's spectral radius at infinite frequency, 0..1 (default "
                     "0.8)");
  command.add_flag("-q,--quiet", o->quiet, "print nothing but warnings and errors");
  command.callback([o] { run(*o); });
}

const bool registered = register_command(
    "simulate",
    "forward dynamics of any described model (MODEL.yaml with joints) from its initial state", 16,
    &setup);

}  // namespace
}  // namespace jointload::app
