// `jointload forward`: the Engin & Moeinzadeh (1982) 2-D forward dynamic knee model
// (lowerlimb/forward_run.hpp). One response -> OUTDIR/forward.csv, forward.sto, summary.yaml;
// --sweep -> OUTDIR/sweep.csv (the report's 30 pulses). Everything is computed before any file is
// written, and the files are staged and put in place as one set (common/output_folder.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "lowerlimb/forward_run.hpp"
#include "report/forward_figures.hpp"
#include "report/forward_outputs.hpp"
#include "report/plausibility.hpp"
#include "report/report.hpp"

namespace jointload::app {
namespace {

struct ForwardOptions {
  std::string case_path;
  std::string out_dir;
  std::optional<double> dt, tolerance, end_time, amplitude, duration, moment, hyperextension;
  std::optional<int> max_iterations;
  std::string pulse;
  bool unilateral = false;
  bool sweep = false;
  bool printed_profile = false;
  bool plots = false;
  FigureCommandOptions figure;
  int threads = 0;
  bool quiet = false;
  bool strict = false;
};

lowerlimb::ForwardCase build_case(const ForwardOptions& o) {
  using namespace lowerlimb;
  ForwardCase c =
      read_forward_case(o.case_path.empty() ? default_forward_case_path() : o.case_path);
  if (o.dt) c.dt_s = *o.dt;
  if (o.tolerance) c.newton.increment_tolerance = *o.tolerance;
  if (o.max_iterations) c.newton.max_iterations = *o.max_iterations;
  if (o.end_time) {
    c.stop_rule = StopRule::EndTime;
    c.end_time_s = *o.end_time;
  }
  if (o.pulse == "rect") c.pulse.shape = PulseShape::Rectangular;
  if (o.pulse == "sine") c.pulse.shape = PulseShape::DecayingSine;
  if (o.amplitude) c.pulse.amplitude_N = *o.amplitude;
  if (o.duration) c.pulse.duration_s = *o.duration;
  if (o.moment) c.pulse.moment_Nm = *o.moment;
  if (o.hyperextension) c.hyperextension_limit_deg = *o.hyperextension;
  if (o.unilateral) c.unilateral_contact = true;
  if (o.printed_profile) c.model.tibia_profile.c[2] = kTibiaX2CoefficientPrinted;
  // Every number option is finite ("--dt inf" would be a 0-step "success"); the case's own
  // plausibility rules (lowerlimb::validate) then apply to the options as to the file.
  for (const auto& [name, value] : {std::pair{"--dt", o.dt},
                                    {"--tolerance", o.tolerance},
                                    {"--end-time", o.end_time},
                                    {"--amplitude", o.amplitude},
                                    {"--duration", o.duration},
                                    {"--moment", o.moment},
                                    {"--hyperextension-limit", o.hyperextension}})
    if (value && !std::isfinite(*value))
      throw InputError(std::string("forward: ") + name + " must be a finite number");
  if (o.dt && !(*o.dt > 0.0)) throw InputError("forward: --dt must be > 0");
  if (o.tolerance && !(*o.tolerance > 0.0)) throw InputError("forward: --tolerance must be > 0");
  if (o.max_iterations && *o.max_iterations < 1)
    throw InputError("forward: --max-iterations must be >= 1");
  if (o.end_time && !(*o.end_time > 0.0)) throw InputError("forward: --end-time must be > 0");
  if (o.duration && !(*o.duration > 0.0)) throw InputError("forward: --duration must be > 0");
  validate(c);
  return c;
}

void run(const ForwardOptions& o) {
  using namespace lowerlimb;
  const ForwardCase c = build_case(o);
  // Staged before the run, so an unusable -o is refused at once; the set appears on commit().
  OutputFolder folder(o.out_dir);
  folder.protect_input(c.source);
  const plot::FigureOptions figure = figure_options(o.figure);
  const std::filesystem::path& out = folder.staging();
  if (o.sweep) {
    const int threads =
        o.threads > 0 ? o.threads
                      : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
    const ForwardSweep sweep =
        run_sweep(c, threads, [&o](const SweepEntry& e, int done, int total) {
          if (o.quiet) return;
          std::cerr << "forward sweep: " << done << "/" << total << " " << pulse_shape_name(e.shape)
                    << " A = " << format_number(e.amplitude_N)
                    << " N, t0 = " << format_number(e.duration_s)
                    << " s: " << stop_name(e.summary.stop)
                    << " at t = " << format_number(e.summary.end_time_s) << " s, flexion "
                    << format_number(e.summary.min_flexion_deg) << " deg\n";
        });
    require_finite(sweep.table, "sweep", {"turning_time_s"});  // NaN: stopped otherwise
    const std::vector<std::string> warnings = report::sweep_warnings(sweep);
    report::handle_warnings(warnings, o.strict, false, std::cerr);
    report::write_sweep_csv((out / "sweep.csv").string(), sweep);
    report::RunReport run_report("jointload forward --sweep: the report's 30 pulse responses");
    run_report.add_input(c.source, "base case");
    for (const std::string& w : warnings) run_report.add_note("Warning: " + w);
    run_report.add_output(out / "sweep.csv", "one row per pulse shape, amplitude and duration");
    if (o.plots) run_report.add_figure(report::write_sweep_figure(sweep, out, figure));
    run_report.write(out);
    folder.commit();
    if (!o.quiet) std::cout << (folder.destination() / "sweep.csv").string() << '\n';
    return;
  }
  const ForwardRun result = run_forward(c);
  if (!result.ok()) throw NumericalError(result.message);
  require_finite(result.table, "forward");  // no result file holds a non-finite number
  const std::vector<std::string> warnings = report::forward_warnings(result);
  report::handle_warnings(warnings, o.strict, false, std::cerr);
  write_csv_and_sto(out / "forward.csv", out / "forward.sto", result.table, "jointload forward",
                    "t_s", true);
  AtomicFile summary(out / "summary.yaml");
  summary.stream() << report::summary_yaml(c, result);
  summary.commit();
  report::RunReport run_report("jointload forward: 2-D knee response to a load pulse");
  run_report.add_input(c.source, "case");
  run_report.add_parameter("pulse", std::string(pulse_shape_name(c.pulse.shape)) +
                                        ", A = " + format_number(c.pulse.amplitude_N) +
                                        " N, t0 = " + format_number(c.pulse.duration_s) + " s");
  run_report.add_parameter("dt_s", format_number(c.dt_s));
  report::add_forward_key_numbers(run_report, result.table);
  for (const std::string& w : warnings) run_report.add_note("Warning: " + w);
  if (o.plots)
    for (const auto& written : report::write_forward_figures(result.table, out, figure))
      run_report.add_figure(written);
  run_report.add_output(out / "forward.csv", "state, forces and energies per time step");
  run_report.add_output(out / "forward.sto", "the same table for OpenSim");
  run_report.add_output(out / "summary.yaml", "turning point, peaks, energy drift, iterations");
  run_report.write(out);
  folder.commit();
  if (!o.quiet) std::cout << (folder.destination() / "forward.csv").string() << '\n';
}

void setup(CLI::App& command) {
  auto options = std::make_shared<ForwardOptions>();
  command.add_option("case", options->case_path,
                     "case YAML (default: the bundled data/forward/default_case.yaml)");
  command
      .add_option("-o,--output", options->out_dir,
                  "output folder: forward.csv, forward.sto (OpenSim), summary.yaml, report.md; "
                  "with --sweep sweep.csv (created; an earlier jointload result there is "
                  "replaced as a whole)")
      ->required();
  command.add_option("--dt", options->dt, "time step, s (report: 1e-4)");
  command.add_option("--tolerance", options->tolerance,
                     "Newton relative increment tolerance (report: 1e-4 = 0.01 %)");
  command.add_option("--max-iterations", options->max_iterations,
                     "Newton iterations per step before step halving (report: 100)");
  command.add_option("--end-time", options->end_time,
                     "run to this time, s, instead of stopping at the turning point");
  command.add_option("--pulse", options->pulse, "pulse shape: rect (eq. 107) | sine (eq. 108)")
      ->check(CLI::IsMember({"rect", "sine"}));
  command.add_option("--amplitude", options->amplitude, "pulse amplitude A, N");
  command.add_option("--duration", options->duration, "pulse duration t0, s");
  command.add_option("--moment", options->moment, "moment amplitude, N m (same time shape)");
  command.add_option("--hyperextension-limit", options->hyperextension,
                     "also stop at this hyperextension, deg (the report allowed 6)");
  command.add_flag("--unilateral", options->unilateral,
                   "unilateral contact: stop with a message when the contact would have to pull");
  command.add_flag("--printed-profile", options->printed_profile,
                   "use eq. 87's printed x'^2 coefficient 1.073446 instead of JNTMDL's 1.0973446");
  command.add_flag("--sweep", options->sweep,
                   "run the report's 30 pulses (2 shapes x 5 amplitudes x 3 durations)");
  command.add_flag("--plots,!--no-plots", options->plots,
                   "also write the figures (PNG + SVG unless --figure-formats, with the numbers "
                   "as CSV) into OUTDIR");
  add_figure_options(command, options->figure);
  command.add_option("--threads", options->threads, "sweep worker threads (default: up to 4)")
      ->check(CLI::NonNegativeNumber);
  command.add_flag("-q,--quiet", options->quiet,
                   "print nothing but warnings and errors (no sweep progress lines)");
  command.add_flag(
      "--strict", options->strict,
      "make warnings errors: energy drift above 1 % of the external work (with --sweep: "
      "of any pulse)");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "forward", "2-D forward dynamic knee model (Engin & Moeinzadeh 1982): pulse response", 40,
    &setup);

}  // namespace
}  // namespace jointload::app
