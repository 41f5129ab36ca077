#pragma once
// Running the knee inverse model over a deep knee bend, for `jointload inverse` and the studies.
// Thread-safe (no globals): each call builds its own model and workspace.
//
// The result's columns are the description's `outputs:` (data/models/outten2005_knee.yaml:
// units in the names, signs in lowerlimb/conventions.hpp section 4), one row per time sample
// t_i = i / (frames - 1), and a *_bw (force / body weight) or *_bwm (torque / (body weight x 1 m))
// copy of every force and torque column in the table view. Audit tables (InverseRunOptions::audit)
// let anyone check each frame by Newton-Euler: model/run_result.hpp.
#include <string>
#include <vector>

#include "common/numeric_table.hpp"
#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/subject.hpp"
#include "lowerlimb/inverse_model.hpp"
#include "lowerlimb/load_frames.hpp"
#include "model/run_result.hpp"

namespace jointload::lowerlimb {

struct InverseRunOptions {
  int frames = 101;
  bool audit = false;
  // Other than tibia: the tf force and torque also in that frame (lowerlimb/load_frames.hpp).
  LoadFrame frame = LoadFrame::tibia;
  std::string model_description;  // empty: the bundled Outten model
  // Threads for the frames (0: every core; model::RunOptions::threads): the same result for any
  // count. 1 inside the studies, which already run one inverse run per core.
  unsigned threads = 1;
};

struct InverseRun {
  std::string subject_name;
  double body_weight_N = 0.0;
  model::RunResult result;  // result.table() is the loads table (physical and normalised)
};

// The loads table of `run` (the columns and numbers of run.result.table(): physical columns, then
// the normalised copies) read in place from run.result.values, without building it row by row: a
// long run's table is checked, summarised and written from this view. `run` must outlive it.
NumericTableView loads_view(const InverseRun& run);

InverseRun run_inverse(const kin::Subject& subject, const kin::FittedKinematics& kinematics,
                       const InverseRunOptions& options);
// On a built model. Throws NumericalError naming the frame when a frame cannot be solved.
InverseRun run_inverse(const InverseModel& model, const InverseRunOptions& options);

// A subject YAML with its fitted kinematics; `parameters_override`, when not empty, replaces the
// subject's `parameters:` file.
struct LoadedSubject {
  kin::Subject subject;
  kin::FittedKinematics kinematics;
};
LoadedSubject load_subject(const std::string& subject_yaml,
                           const std::string& parameters_override = "");
// data_dir()/subjects/sample_normal.yaml
std::string default_subject_path();

}  // namespace jointload::lowerlimb
