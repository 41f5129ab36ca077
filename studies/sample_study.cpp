#include "studies/sample_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/output_folder.hpp"
#include "common/progress.hpp"
#include "lowerlimb/compartment_split.hpp"

namespace jointload::studies {

namespace fs = std::filesystem;

SampleStudy run_sample_study(const std::string& subject_yaml, int frames,
                             const std::string& parameters_override) {
  const Stopwatch watch;
  const lowerlimb::LoadedSubject loaded =
      lowerlimb::load_subject(subject_yaml, parameters_override);
  lowerlimb::InverseRunOptions options;
  options.frames = frames;
  SampleStudy study;
  study.subject = loaded.subject;
  study.run = lowerlimb::run_inverse(loaded.subject, loaded.kinematics, options);
  study.seconds = watch.seconds();
  return study;
}

void write_sample_outputs(const SampleStudy& study, const fs::path& destination,
                          const SampleOutputOptions& options) {
  OutputFolder out(destination);
  write_sample_outputs(study, out, options);
  out.commit();
}

void write_sample_outputs(const SampleStudy& study, OutputFolder& out,
                          const SampleOutputOptions& options) {
  write_sample_outputs(study, study.run.result.table(), out, options);
}

void write_sample_outputs(const SampleStudy& study, const NumericTableView& loads,
                          OutputFolder& out, const SampleOutputOptions& options) {
  const std::vector<std::string> inputs = report::subject_input_files(study.subject);
  for (const std::string& file : inputs) out.protect_input(file);
  const fs::path& folder = out.staging();
  report::RunReport run_report(options.command + ": " + study.subject.name);
  for (const std::string& file : inputs) run_report.add_input(file);
  run_report.add_parameter("subject", study.subject.name + " (" + study.subject.group + ", " +
                                          kin::to_string(study.subject.side) + " knee, facing " +
                                          kin::to_string(study.subject.facing) + ")");
  run_report.add_parameter("body weight", format_number(study.subject.body_weight_N) + " N");
  run_report.add_parameter("maximum flexion",
                           format_number(study.subject.max_flexion_deg) + " deg");
  run_report.add_parameter("frames", std::to_string(loads.row_count()));
  if (!study.subject.provenance.empty())
    run_report.add_note("Provenance: " + study.subject.provenance);
  report::add_inverse_key_numbers(run_report, loads, options.thesis_reference);
  for (const std::string& w : study.run.result.warnings) run_report.add_note("Warning: " + w);
  for (const std::string& w : options.warnings) run_report.add_note("Warning: " + w);
  for (const std::string& w : lowerlimb::lift_off_warnings(study.run.result, "flexion_deg"))
    run_report.add_note("Note: " + w + " (two-point split, lowerlimb/compartment_split.hpp).");
  report::write_inverse_outputs(study.run, study.subject, loads, folder);
  if (options.plots)
    for (const plot::WrittenFigure& f :
         report::write_inverse_figures(loads, folder, options.figure))
      run_report.add_figure(f);
  run_report.add_output(folder / "loads.csv",
                        "every unknown and derived load per frame (SI and BW)");
  run_report.add_output(folder / "loads.sto", "the same as an OpenSim storage file");
  run_report.add_output(folder / "summary.yaml", "peak of every column with its flexion and t");
  run_report.add_note(
      "Signs: lowerlimb/conventions.hpp section 4 (the thesis's figure captions). Time t runs over "
      "the deep knee bend from 0 to 1 (Outten eq. 2.2.1).");
  run_report.write(folder);
}

}  // namespace jointload::studies
