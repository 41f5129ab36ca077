// jointload kane MODEL.yaml MOTION.csv -o OUT: any described model (model/description.hpp) solved
// frame by frame from a motion table (model/motion_table.hpp), with the Newton-Euler audit.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "common/table.hpp"
#include "model/compile.hpp"
#include "model/motion_table.hpp"
#include "model/solve.hpp"
#include "report/plausibility.hpp"
#include "report/report.hpp"
#include "report/run_outputs.hpp"

namespace jointload::app {
namespace {

struct KaneOptions {
  std::string model;
  std::string motion;
  std::string output;
  double body_weight_N = 0.0;
  bool audit = false;
  bool quiet = false;
  bool strict = false;
};

void run(const KaneOptions& o) {
  if (!(o.body_weight_N >= 0.0) || !std::isfinite(o.body_weight_N))
    throw InputError("--body-weight: must be a finite weight > 0 (N)");
  OutputFolder out(o.output);
  out.protect_input(o.model);
  out.protect_input(o.motion);
  const Table table = read_csv(o.motion);
  model::ElementRegistry registry;
  model::register_motion_table(registry, table);
  const model::Model m = model::compile_model(o.model, registry);
  for (const std::string& file : m.files) out.protect_input(file);
  model::RunOptions options;
  options.audit = o.audit;
  options.body_weight_N = o.body_weight_N;
  const model::RunResult result = model::run_frames(m, model::motion_table_times(table), options);
  // One line per kind of doubt; --strict makes the first an error (report/plausibility.hpp).
  const NumericTable loads = result.table();
  require_finite(loads, "loads");  // before the warnings: an overflow is the one error line
  const std::vector<std::string> warnings = report::run_warnings(result, loads);
  report::handle_warnings(warnings, o.strict, o.quiet, std::cerr);

  report::RunOutputInfo info;
  info.heading = "jointload kane: peak of every loads.csv column (" + m.title + ")";
  info.sto_name = "jointload kane " + m.name;
  info.time_column = "time_s";
  info.located_by = {"time_s"};
  info.header = {{"motion", o.motion}};
  if (o.body_weight_N > 0.0) info.numbers = {{"body_weight_N", o.body_weight_N}};
  report::write_run_outputs(result, info, out.staging());

  report::RunReport run_report("jointload kane: " + m.title);
  for (const std::string& file : m.files) run_report.add_input(file, "model");
  run_report.add_input(o.motion, "motion table");
  run_report.add_parameter("frames", std::to_string(result.frames));
  run_report.add_parameter("bodies, speeds, unknowns", std::to_string(m.kane.body_count()) + ", " +
                                                           std::to_string(m.kane.speed_count()) +
                                                           ", " +
                                                           std::to_string(m.kane.unknown_count()));
  run_report.add_parameter("largest condition estimate",
                           format_number(result.max_condition_estimate));
  for (const std::string& w : result.warnings) run_report.add_note("Warning: " + w);
  for (const std::string& w : warnings) run_report.add_note("Warning: " + w);
  run_report.add_output(out.staging() / "loads.csv", "every output column per frame");
  run_report.add_output(out.staging() / "loads.sto", "the same as an OpenSim storage file");
  run_report.add_output(out.staging() / "summary.yaml",
                        "each column's unit, frame and sign convention, and its peaks");
  if (o.audit)
    run_report.add_output(out.staging() / "audit_bodies.csv",
                          "per frame and body: mass, pose, inertia, velocities, accelerations");
  if (o.audit)
    run_report.add_output(
        out.staging() / "audit_loads.csv",
        "per frame: every load on every body (point, force, couple; ground axes)");
  run_report.write(out.staging());
  out.commit();
  if (!o.quiet)
    std::cout << "jointload kane: " << m.name << ", " << result.frames << " frames -> "
              << out.destination().string() << '\n';
}

void setup(CLI::App& command) {
  auto o = std::make_shared<KaneOptions>();
  command.add_option("model", o->model, "model description (YAML, format jointload-model-1)")
      ->required();
  command
      .add_option("motion", o->motion,
                  "motion table (CSV: time_s, per body B_x_m.. B_angle1_deg.., optional "
                  "velocities/accelerations, known-load inputs NAME_x_N..)")
      ->required();
  command
      .add_option("-o,--output", o->output,
                  "output folder: loads.csv, loads.sto, summary.yaml, report.md (created; an "
                  "earlier jointload result there is replaced as a whole)")
      ->required();
  command.add_option("--body-weight", o->body_weight_N,
                     "body weight [N] for the normalised *_bw / *_bwm columns (default: none)");
  command.add_flag("--audit", o->audit,
                   "also write audit_bodies.csv and audit_loads.csv for a Newton-Euler check");
  command.add_flag("-q,--quiet", o->quiet, "no progress or warnings on the terminal");
  command.add_flag("--strict", o->strict,
                   "make warnings errors: ill-conditioned frames (condition estimate > 1e8), "
                   "with --body-weight loads beyond 20 BW");
  command.callback([o] { run(*o); });
}

const bool registered = register_command(
    "kane",
    "solve any described model (MODEL.yaml) frame by frame from a motion table (MOTION.csv)", 15,
    &setup);

}  // namespace
}  // namespace jointload::app
