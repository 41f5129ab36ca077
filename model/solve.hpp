#pragma once
// Solving a compiled model frame by frame (the pipeline of model/model.hpp) and a whole run
// into a typed model::RunResult.
#include <functional>
#include <string>
#include <vector>

#include "kane/kane.hpp"
#include "model/model.hpp"
#include "model/run_result.hpp"

namespace jointload::model {

// One frame at time t (the motion source decides what t means: normalised deep-knee-bend time,
// or seconds of a trial). Allocation-free. The status says whether data.row holds a result.
const FrameStatus& solve_frame(const Model& model, Data& data, double t,
                               const kane::SolveOptions& options = {});

// One line for a failed or flagged frame, e.g. "frame 12 (t = 0.24): patella statics singular
// ..."; `context` names the instant.
std::string describe(const Model& model, const FrameStatus& status, const std::string& context);
std::string frame_context(int frame, double t);

struct RunOptions {
  double body_weight_N = 0.0;  // > 0: normalised (*_bw, *_bwm) copies in the result's table
  bool audit = false;          // per-body motion and every load per frame (Newton-Euler check)
  kane::SolveOptions solve;
  // Worker threads for the frames (0: every core). Frames are independent (elements hold no state
  // between frames, model/model.hpp), so the result is the same bytes for any count; runs with
  // audit tables are solved on one thread.
  unsigned threads = 1;
};

// Solves every time (in order, or in blocks of consecutive frames on `threads` workers). Throws
// NumericalError naming the first frame that has no result (singular, rank deficient, a model's own
// failure); ill-conditioned frames are solved and listed in RunResult::warnings.
RunResult run_frames(const Model& model, const std::vector<double>& times,
                     const RunOptions& options);

}  // namespace jointload::model
