#include "lowerlimb/inverse_run.hpp"

#include "common/error.hpp"
#include "common/output.hpp"
#include "model/solve.hpp"

namespace jointload::lowerlimb {

InverseRun run_inverse(const InverseModel& model, const InverseRunOptions& options) {
  if (options.frames < 2) throw InputError("--frames: need at least 2 frames");
  InverseRun run;
  run.subject_name = model.subject.name;
  run.body_weight_N = model.subject.body_weight_N;
  std::vector<double> times(static_cast<std::size_t>(options.frames));
  for (int f = 0; f < options.frames; ++f)
    times[static_cast<std::size_t>(f)] = static_cast<double>(f) / (options.frames - 1);
  model::RunOptions run_options;
  run_options.body_weight_N = run.body_weight_N;
  run_options.audit = options.audit || options.frame != LoadFrame::tibia;
  run_options.threads = options.threads;
  run.result = model::run_frames(model.model, times, run_options);
  if (options.frame != LoadFrame::tibia) {
    add_load_frame_columns(run.result, options.frame);
    if (!options.audit) {
      run.result.audit_bodies = {};
      run.result.audit_loads = {};
    }
  }
  return run;
}

InverseRun run_inverse(const kin::Subject& subject, const kin::FittedKinematics& kinematics,
                       const InverseRunOptions& options) {
  return run_inverse(build_inverse_model(subject, kinematics, options.model_description), options);
}

LoadedSubject load_subject(const std::string& subject_yaml,
                           const std::string& parameters_override) {
  LoadedSubject loaded;
  loaded.subject = kin::read_subject(subject_yaml);
  if (!parameters_override.empty()) loaded.subject.parameters_path = parameters_override;
  loaded.kinematics = kin::FittedKinematics::from_subject(loaded.subject);
  return loaded;
}

std::string default_subject_path() {
  return (data_dir() / "subjects" / "sample_normal.yaml").string();
}

}  // namespace jointload::lowerlimb
