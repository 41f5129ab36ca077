// `jointload inverse [SUBJECT.yaml] -o OUTDIR [--frames N] [--audit] [--parameters P.yaml]`:
// the 3-D inverse model (lowerlimb/inverse_run.hpp) over the subject's deep knee bend.
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "lowerlimb/compartment_split.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "report/plausibility.hpp"
#include "studies/sample_study.hpp"

namespace jointload::app {
namespace {

struct InverseOptions {
  std::string subject;
  std::string output;
  std::string parameters;
  int frames = 101;
  bool audit = false;
  bool plots = false;
  FigureCommandOptions figure;
  bool quiet = false;
  bool strict = false;
  std::string frame = "tibia";
};

void run(const InverseOptions& o) {
  // Staged before the run: an unusable -o is refused at once, and an interrupted run leaves the
  // previous set or nothing new.
  OutputFolder out(o.output);
  const plot::FigureOptions figure = figure_options(o.figure);
  const std::string path = o.subject.empty() ? lowerlimb::default_subject_path() : o.subject;
  const lowerlimb::LoadedSubject loaded = lowerlimb::load_subject(path, o.parameters);
  lowerlimb::InverseRunOptions options;
  options.frames = o.frames;
  options.audit = o.audit;
  options.frame = lowerlimb::load_frame_from_text(o.frame, "--frame");
  options.threads = 0;  // every core: one run, many frames
  // The run goes into the study as it is (a 100,000-frame run holds tens of MB, not copied), and
  // its loads table is read in place (lowerlimb::loads_view), not built row by row.
  const studies::SampleStudy study{
      loaded.subject, lowerlimb::run_inverse(loaded.subject, loaded.kinematics, options), 0.0};
  const NumericTableView loads = lowerlimb::loads_view(study.run);
  // One line per kind of doubt; --strict makes the first an error (report/plausibility.hpp).
  require_finite(loads, "loads");  // before the warnings: an overflow is the one error line
  std::vector<std::string> warnings = report::run_warnings(study.run.result, loads);
  for (std::string& w :
       report::fitted_range_warnings(loads, loaded.kinematics.fitted_min_flexion_deg(),
                                     loaded.kinematics.fitted_max_flexion_deg()))
    warnings.push_back(std::move(w));
  report::handle_warnings(warnings, o.strict, false, std::cerr);
  // The same writer as `jointload study sample`: loads.csv/.sto, summary.yaml, (audit), figures
  // with --plots, and report.md.
  studies::SampleOutputOptions output;
  output.plots = o.plots;
  output.figure = figure;
  output.thesis_reference = o.subject.empty() && o.parameters.empty();  // the bundled inputs
  output.command = "jointload inverse";
  output.warnings = warnings;
  studies::write_sample_outputs(study, loads, out, output);
  out.commit();
  if (o.quiet) return;
  // Lift-off is a result of the two-point split, not a failure: a note once the set is written.
  for (const std::string& note : lowerlimb::lift_off_warnings(study.run.result, "flexion_deg"))
    std::cerr << "jointload: note: " << note << '\n';
  std::cout << "jointload inverse: " << loaded.subject.name << ", " << study.run.result.frames
            << " frames -> " << o.output << '\n';
}

void setup(CLI::App& command) {
  auto options = std::make_shared<InverseOptions>();
  command.add_option("subject", options->subject,
                     "subject YAML naming a registration table (CSV or OpenSim .mot/.sto) or a "
                     "fitted-kinematics YAML (default: the bundled sample normal subject)");
  command
      .add_option("-o,--output", options->output,
                  "output folder: loads.csv, loads.sto (OpenSim), summary.yaml, report.md "
                  "(created; an earlier jointload result there is replaced as a whole)")
      ->required();
  command.add_option("--frames", options->frames, "time samples over t in [0, 1] (default 101)")
      ->check(CLI::Range(2, 1000000));
  command.add_flag("--audit", options->audit,
                   "also write audit_bodies.csv and audit_loads.csv (Newton-Euler check data)");
  command.add_flag("--plots,!--no-plots", options->plots,
                   "also write Outten's Figures 3.4-3.12 (PNG and SVG unless --figure-formats, "
                   "with the numbers as CSV)");
  add_figure_options(command, options->figure);
  command.add_option("--parameters", options->parameters,
                     "parameter YAML deep-merged over the bundled defaults (replaces the "
                     "subject's `parameters:`)");
  command.add_option(
      "--frame", options->frame,
      "also give the femur's force and torque on the tibia in this frame: tibia "
      "(default: only the standard tibia-axes columns), femur, ground, or jcs (Grood & "
      "Suntay); columns tf_on_tibia_FRAME_AXIS_N");
  command.add_flag("-q,--quiet", options->quiet, "print nothing but warnings and errors");
  command.add_flag("--strict", options->strict,
                   "make warnings errors: flexion outside the fitted range, loads beyond 20 BW, "
                   "ill-conditioned frames (condition estimate > 1e8)");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "inverse", "3-D inverse model (Outten 2005): joint loads of a deep knee bend", 10, &setup);

}  // namespace
}  // namespace jointload::app
