// `jointload inverse [SUBJECT.yaml] -o OUTDIR [--frames N] [--audit] [--parameters P.yaml]`:
// the 3-D inverse model (lowerlimb/inverse_run.hpp) over the subject's deep knee bend.
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "lowerlimb/compartment_split.hpp"
#include "lowerlimb/inverse_run.hpp"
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
  bool quiet = false;
  std::string frame = "tibia";
};

void run(const InverseOptions& o) {
  const std::string path = o.subject.empty() ? lowerlimb::default_subject_path() : o.subject;
  const lowerlimb::LoadedSubject loaded = lowerlimb::load_subject(path, o.parameters);
  lowerlimb::InverseRunOptions options;
  options.frames = o.frames;
  options.audit = o.audit;
  options.frame = lowerlimb::load_frame_from_text(o.frame, "--frame");
  const lowerlimb::InverseRun result =
      lowerlimb::run_inverse(loaded.subject, loaded.kinematics, options);
  for (const std::string& warning : result.result.warnings)
    std::cerr << "jointload: warning: " << warning << '\n';
  // Lift-off is a result of the two-point split, not a failure: a note, silenced by -q.
  if (!o.quiet)
    for (const std::string& note : lowerlimb::lift_off_warnings(result.result, "flexion_deg"))
      std::cerr << "jointload: note: " << note << '\n';
  // The same writer as `jointload study sample`: loads.csv/.sto, summary.yaml, (audit), figures
  // with --plots, and report.md.
  studies::SampleStudy study{loaded.subject, result, 0.0};
  studies::SampleOutputOptions output;
  output.plots = o.plots;
  output.thesis_reference = o.subject.empty() && o.parameters.empty();  // the bundled inputs
  output.command = "jointload inverse";
  studies::write_sample_outputs(study, o.output, output);
  if (o.quiet) return;
  std::cout << "jointload inverse: " << loaded.subject.name << ", " << result.result.frames
            << " frames -> " << o.output << '\n';
}

void setup(CLI::App& command) {
  auto options = std::make_shared<InverseOptions>();
  command.add_option("subject", options->subject,
                     "subject YAML naming a registration table (CSV or OpenSim .mot/.sto) or a "
                     "fitted-kinematics YAML (default: the bundled sample normal subject)");
  command
      .add_option("-o,--output", options->output,
                  "output folder: loads.csv, loads.sto (OpenSim), summary.yaml, "
                  "report.md")
      ->required();
  command.add_option("--frames", options->frames, "time samples over t in [0, 1] (default 101)")
      ->check(CLI::Range(2, 1000000));
  command.add_flag("--audit", options->audit,
                   "also write audit_bodies.csv and audit_loads.csv (Newton-Euler check data)");
  command.add_flag("--plots,!--no-plots", options->plots,
                   "also write Outten's Figures 3.4-3.12 (PNG and SVG, with the numbers as CSV)");
  command.add_option("--parameters", options->parameters,
                     "parameter YAML deep-merged over the bundled defaults (replaces the "
                     "subject's `parameters:`)");
  command.add_option(
      "--frame", options->frame,
      "also give the femur's force and torque on the tibia in this frame: tibia "
      "(default: only the standard tibia-axes columns), femur, ground, or jcs (Grood & "
      "Suntay); columns tf_on_tibia_FRAME_AXIS_N");
  command.add_flag("-q,--quiet", options->quiet, "print nothing but warnings and errors");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "inverse", "3-D inverse model (Outten 2005): joint loads of a deep knee bend", 10, &setup);

}  // namespace
}  // namespace jointload::app
