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

NumericTableView loads_view(const InverseRun& run) {
  // The layout of model::RunResult::table(); a normalised column divides by the body weight as
  // that does, so every number is the same double.
  const model::RunResult& result = run.result;
  const std::vector<model::OutputColumn>& schema = result.schema.columns;
  std::vector<std::string> columns;
  std::vector<std::size_t> source;
  std::vector<double> divisor;
  for (std::size_t c = 0; c < schema.size(); ++c) {
    columns.push_back(schema[c].name);
    source.push_back(c);
    divisor.push_back(1.0);
  }
  if (result.body_weight_N > 0.0)
    for (std::size_t c = 0; c < schema.size(); ++c) {
      if (schema[c].normalise == model::Normalisation::None) continue;
      columns.push_back(schema[c].normalised_name());
      source.push_back(c);
      divisor.push_back(result.body_weight_N);
    }
  return NumericTableView(std::move(columns), result.values.data(), result.frames, schema.size(),
                          std::move(source), std::move(divisor));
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
