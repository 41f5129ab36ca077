// `jointload forward3d`: Engin & Moeinzadeh's (1982) 3-D two-contact knee on the engine's forward
// dynamics (lowerlimb/forward_knee3d_run.hpp). One response -> OUTDIR/forward3d.csv, forward3d.sto,
// summary.yaml, report.md and the figures. Everything is computed before any file is written, and
// the files are staged and put in place as one set (common/output_folder.hpp).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "lowerlimb/forward_knee3d_case.hpp"
#include "lowerlimb/forward_knee3d_run.hpp"
#include "report/forward3d_figures.hpp"
#include "report/report.hpp"

namespace jointload::app {
namespace {

struct Forward3dOptions {
  std::string case_path;
  std::string out_dir;
  std::optional<double> dt, end_time, anterior, varus, internal, duration;
  std::string pulse, contact;
  bool plots = true;
  bool quiet = false;
  FigureCommandOptions figure;
};

lowerlimb::Knee3dCase build_case(const Forward3dOptions& o) {
  using namespace lowerlimb;
  Knee3dCase c =
      read_forward3d_case(o.case_path.empty() ? default_forward3d_case_path() : o.case_path);
  for (const auto& [name, value] : {std::pair{"--dt", o.dt},
                                    {"--end-time", o.end_time},
                                    {"--anterior", o.anterior},
                                    {"--varus", o.varus},
                                    {"--internal-rotation", o.internal},
                                    {"--duration", o.duration}})
    if (value && !std::isfinite(*value))
      throw InputError(std::string("forward3d: ") + name + " must be a finite number");
  if (o.dt) {
    if (!(*o.dt > 0.0)) throw InputError("forward3d: --dt must be > 0");
    c.dt_s = *o.dt;
  }
  if (o.end_time) {
    if (!(*o.end_time > 0.0)) throw InputError("forward3d: --end-time must be > 0");
    c.stop_rule = StopRule::EndTime;
    c.end_time_s = *o.end_time;
  }
  if (o.duration) {
    if (!(*o.duration > 0.0)) throw InputError("forward3d: --duration must be > 0");
    c.pulse.shape.duration_s = *o.duration;
  }
  if (o.pulse == "rect") c.pulse.shape.shape = PulseShape::Rectangular;
  if (o.pulse == "sine") c.pulse.shape.shape = PulseShape::DecayingSine;
  if (o.anterior) c.pulse.force_N.x() = -*o.anterior;
  if (o.varus) c.pulse.torque_Nm.x() = *o.varus;
  if (o.internal) c.pulse.torque_Nm.y() = *o.internal;
  if (o.contact == "bilateral") c.unilateral_contact = false;
  if (o.contact == "unilateral") c.unilateral_contact = true;
  validate(c);
  return c;
}

std::string summary_yaml(const lowerlimb::Knee3dCase& c, const lowerlimb::Knee3dRun& r) {
  using lowerlimb::kCondyleCount;
  using lowerlimb::kCondyleNames;
  const lowerlimb::Knee3dSummary& s = r.summary;
  std::ostringstream y;
  y << "# jointload forward3d: Engin's 3-D knee, summary (SI units)\n";
  y << "case: " << c.source << "\n";
  y << "stop: " << lowerlimb::stop_name(s.stop) << "\n";
  y << "end_time_s: " << format_number(s.end_time_s) << "\n";
  y << "turning_time_s: "
    << (std::isnan(s.turning_time_s) ? "null" : format_number(s.turning_time_s)) << "\n";
  y << "start_flexion_deg: " << format_number(s.start.flexion_deg) << "\n";
  y << "start_varus_deg: " << format_number(s.start.varus_deg) << "\n";
  y << "min_flexion_deg: " << format_number(s.min_flexion_deg) << "\n";
  y << "max_abs_varus_deg: " << format_number(s.max_abs_varus_deg) << "\n";
  y << "max_abs_internal_rotation_deg: " << format_number(s.max_abs_internal_rotation_deg) << "\n";
  for (int k = 0; k < kCondyleCount; ++k) {
    y << "peak_" << kCondyleNames[k] << "_contact_N: " << format_number(s.peak_contact_N[k])
      << "\n";
    y << "min_" << kCondyleNames[k] << "_contact_N: " << format_number(s.min_contact_N[k]) << "\n";
  }
  y << "peak_ligament_N:\n";
  for (std::size_t i = 0; i < r.model.ligaments.size(); ++i)
    y << "  " << r.model.ligaments[i].name << ": " << format_number(s.peak_ligament_N[i]) << "\n";
  y << "work_J: " << format_number(s.work_J) << "\n";
  y << "max_energy_balance_pct: " << format_number(s.max_drift_pct) << "\n";
  y << "max_contact_residual_m: " << format_number(s.max_constraint_residual_m) << "\n";
  y << "steps: " << s.steps << "\n";
  y << "mean_newton_iterations: " << format_number(s.mean_iterations) << "\n";
  y << "lift_offs: " << s.lift_offs << "\nimpacts: " << s.impacts << "\n";
  y << "energy_lost_J: " << format_number(s.energy_lost_J) << "\n";
  y << "events:" << (r.events.empty() ? " []\n" : "\n");
  for (const lowerlimb::Knee3dEvent& e : r.events)
    y << "  - {t_s: " << format_number(e.t_s) << ", condyle: " << e.condyle << ", kind: " << e.kind
      << ", approach_m_per_s: " << format_number(e.approach_m_per_s)
      << ", energy_lost_J: " << format_number(e.energy_lost_J) << "}\n";
  if (!r.message.empty()) y << "message: \"" << r.message << "\"\n";
  return y.str();
}

void run(const Forward3dOptions& o) {
  using namespace lowerlimb;
  const Knee3dCase c = build_case(o);
  const plot::FigureOptions figure_format = figure_options(o.figure);  // checked before the run
  OutputFolder folder(o.out_dir);
  folder.protect_input(c.source);
  const std::filesystem::path& out = folder.staging();
  const Knee3dRun result = run_forward3d(c);
  if (!result.ok()) throw NumericalError(result.message);
  require_finite(result.table, "forward3d");
  write_csv_and_sto(out / "forward3d.csv", out / "forward3d.sto", result.table,
                    "jointload forward3d", "t_s", true);
  AtomicFile summary(out / "summary.yaml");
  summary.stream() << summary_yaml(c, result);
  summary.commit();
  report::RunReport run_report("jointload forward3d: Engin's 3-D knee, response to a load pulse");
  run_report.add_input(c.source, "case");
  std::ostringstream pulse;
  pulse << pulse_shape_name(c.pulse.shape.shape)
        << ", t0 = " << format_number(c.pulse.shape.duration_s) << " s, anterior "
        << format_number(-c.pulse.force_N.x()) << " N, varus "
        << format_number(c.pulse.torque_Nm.x()) << " N m, internal rotation "
        << format_number(c.pulse.torque_Nm.y()) << " N m";
  run_report.add_parameter("pulse", pulse.str());
  run_report.add_parameter("contact", c.unilateral_contact ? "unilateral" : "bilateral");
  run_report.add_parameter("dt_s", format_number(c.dt_s));
  run_report.add_parameter("start", "flexion " + format_number(c.start.flexion_deg) +
                                        " deg (varus from the contact equations: " +
                                        format_significant(result.summary.start.varus_deg, 4) +
                                        " deg)");
  run_report.add_parameter("stop", std::string(stop_name(result.summary.stop)) + " at " +
                                       format_significant(result.summary.end_time_s, 6) + " s");
  report::add_forward3d_key_numbers(run_report, result);
  for (const Knee3dEvent& e : result.events)
    run_report.add_note(
        (e.kind == "lift_off" ? "Lift-off of the " : "Re-contact (plastic impact) of the ") +
        e.condyle + " condyle at t = " + format_significant(e.t_s, 6) + " s" +
        (e.kind == "impact" ? ", approach " + format_significant(e.approach_m_per_s, 3) + " m/s, " +
                                  format_significant(e.energy_lost_J, 3) + " J lost"
                            : "") +
        ".");
  if (o.plots)
    for (const auto& figure : report::write_forward3d_figures(result.table, out, figure_format))
      run_report.add_figure(figure);
  run_report.add_output(
      out / "forward3d.csv",
      "6-DOF motion, contact forces and points, bundle forces, energies per step");
  run_report.add_output(out / "forward3d.sto", "the same table for OpenSim");
  run_report.add_output(out / "summary.yaml", "stop, peaks, energy balance, lift-off events");
  run_report.write(out);
  folder.commit();
  if (!o.quiet) std::cout << (folder.destination() / "forward3d.csv").string() << '\n';
}

void setup(CLI::App& command) {
  auto options = std::make_shared<Forward3dOptions>();
  command.add_option("case", options->case_path,
                     "case YAML (default: the bundled data/forward3d/default_case.yaml)");
  command
      .add_option("-o,--output", options->out_dir,
                  "output folder: forward3d.csv, forward3d.sto (OpenSim), summary.yaml, report.md "
                  "and figures (created; an earlier jointload result there is replaced as a whole)")
      ->required();
  command.add_option("--dt", options->dt, "time step, s");
  command.add_option("--end-time", options->end_time,
                     "run to this time, s (instead of the case's stop rule)");
  command.add_option("--pulse", options->pulse, "pulse shape: rect (eq. 107) | sine (eq. 108)")
      ->check(CLI::IsMember({"rect", "sine"}));
  command.add_option("--duration", options->duration, "pulse duration t0, s");
  command.add_option("--anterior", options->anterior,
                     "anterior force amplitude, N, along -x' through the tibial centre of mass "
                     "(negative: posterior)");
  command.add_option("--varus", options->varus, "varus torque amplitude about x', N m");
  command.add_option("--internal-rotation", options->internal,
                     "internal-rotation torque amplitude about the tibial axis y', N m");
  command
      .add_option("--contact", options->contact,
                  "bilateral (the report) | unilateral (a condyle lifts off when its force "
                  "would pull and re-contacts with a plastic impact)")
      ->check(CLI::IsMember({"bilateral", "unilateral"}));
  command.add_flag("--plots,!--no-plots", options->plots,
                   "write the figures (PNG + SVG unless --figure-formats, with their numbers as "
                   "CSV; default on)");
  add_figure_options(command, options->figure);
  command.add_flag("-q,--quiet", options->quiet, "print nothing but warnings and errors");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "forward3d",
    "3-D two-contact forward dynamic knee (Engin & Moeinzadeh 1982 on the engine): pulse response",
    41, &setup);

}  // namespace
}  // namespace jointload::app
