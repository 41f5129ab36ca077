#include "model/solve.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.hpp"
#include "common/parallel.hpp"

namespace jointload::model {
namespace {

void evaluate_outputs(const Model& model, Data& data) {
  for (std::size_t c = 0; c < model.outputs.size(); ++c) {
    const CompiledOutput& o = model.outputs[c];
    double value = 0.0;
    if (o.kind == CompiledOutput::Kind::Sum) {
      for (std::size_t k = 0; k < o.slots.size(); ++k)
        value += o.signs[k] * data.quantity(o.slots[k]);
    } else {
      for (const int slot : o.slots) value += data.quantity(slot) * data.quantity(slot);
      value = std::sqrt(value);
    }
    data.row[c] = o.scale * value;
  }
}

void add_audit_header(RunResult& run) {
  std::vector<std::string>& b = run.audit_bodies.columns;
  b = {"frame", "t", "body_id", "mass_kg", "com_x_m", "com_y_m", "com_z_m"};
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) b.push_back("R" + std::to_string(i) + std::to_string(j));
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) b.push_back("I" + std::to_string(i) + std::to_string(j));
  const std::pair<const char*, const char*> vectors[] = {
      {"vcom_", "_m_s"}, {"acom_", "_m_s2"}, {"w_", "_rad_s"}, {"alpha_", "_rad_s2"}};
  for (const auto& [prefix, unit] : vectors)
    for (const char* axis : {"x", "y", "z"}) b.push_back(prefix + std::string(axis) + unit);
  run.audit_loads.columns = {"frame", "t",    "body_id", "load_id", "px_m",  "py_m", "pz_m",
                             "fx_N",  "fy_N", "fz_N",    "tx_Nm",   "ty_Nm", "tz_Nm"};
}

void add_audit_rows(const Model& model, const Data& data, int frame, double t,
                    std::vector<kane::ResolvedLoad>& resolved, std::map<std::string, int>& ids,
                    RunResult& run) {
  const kane::Model& k = model.kane;
  for (int b = 0; b < k.body_count(); ++b) {
    const kane::BodyMotion& m = data.kane.motion[static_cast<std::size_t>(b)];
    const kane::Body& body = k.body(kane::BodyId{b});
    std::vector<double> row = {double(frame), t, double(b), body.mass};
    for (int i = 0; i < 3; ++i) row.push_back(m.position[i]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(m.rotation(i, j));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(body.central_inertia(i, j));
    for (const Eigen::Vector3d* v :
         {&m.velocity, &m.acceleration, &m.angular_velocity, &m.angular_acceleration})
      for (int i = 0; i < 3; ++i) row.push_back((*v)[i]);
    run.audit_bodies.add_row(std::move(row));
  }
  kane::resolve_loads(k, data.kane, resolved);
  for (const kane::ResolvedLoad& l : resolved) {
    const std::string name = kane::load_name(k, l.load) + (l.reaction ? ":reaction" : "");
    auto it = ids.find(name);
    if (it == ids.end()) {
      it = ids.emplace(name, static_cast<int>(run.audit_load_names.size())).first;
      run.audit_load_names.push_back(name);
    }
    std::vector<double> row = {double(frame), t, double(l.body.index), double(it->second)};
    for (const Eigen::Vector3d* v : {&l.point, &l.force, &l.couple})
      for (int i = 0; i < 3; ++i) row.push_back((*v)[i]);
    run.audit_loads.add_row(std::move(row));
  }
}

}  // namespace

const FrameStatus& solve_frame(const Model& model, Data& data, double t,
                               const kane::SolveOptions& options) {
  FrameStatus& status = data.status;
  status.model_failed = false;
  status.model_message.clear();
  data.quantity(model.time_slot) = t;
  for (const auto& element : model.elements)
    if (!element->before_solve(model, data, t)) {
      status.model_failed = true;
      status.solve = kane::SolveStatus{};
      return status;
    }
  status.solve = kane::assemble_and_solve(model.kane, data.kane, options);
  if (!status.solve.solved()) return status;
  for (std::size_t k = 0; k < model.unknown_slot.size(); ++k)
    data.quantity(model.unknown_slot[k]) = data.kane.unknowns(static_cast<Eigen::Index>(k));
  for (std::size_t d = 0; d < model.dependent_slot.size(); ++d) {
    const int row = model.kane.load(model.dependent_loads[d]).dependent_index;
    double magnitude = data.kane.dependent_known(row);
    for (int k = 0; k < model.kane.unknown_count(); ++k)
      magnitude += data.kane.dependent_coefficient(row, k) * data.kane.unknowns(k);
    data.quantity(model.dependent_slot[d]) = magnitude;
  }
  for (const auto& element : model.elements) element->after_solve(model, data);
  evaluate_outputs(model, data);
  return status;
}

std::string frame_context(int frame, double t) {
  return "frame " + std::to_string(frame) + " (t = " + format_number(t) + ")";
}

std::string describe(const Model& model, const FrameStatus& status, const std::string& context) {
  if (status.model_failed) return context + ": " + status.model_message;
  return kane::describe(model.kane, status.solve, context);
}

namespace {

// Frames [first, last) with their own Data into run.values (already sized); warnings and the
// largest condition estimate into the block's own slots. Throws at the block's first failure.
struct BlockOutcome {
  std::vector<std::string> warnings;
  double max_condition_estimate = 0.0;
};

void solve_block(const Model& model, const std::vector<double>& times, std::size_t first,
                 std::size_t last, const RunOptions& options, RunResult& run,
                 BlockOutcome& outcome) {
  Data data(model);
  const std::size_t width = model.schema.columns.size();
  for (std::size_t f = first; f < last; ++f) {
    const int frame = static_cast<int>(f);
    const FrameStatus& status = solve_frame(model, data, times[f], options.solve);
    if (!status.ok()) throw NumericalError(describe(model, status, frame_context(frame, times[f])));
    if (status.ill_conditioned())
      outcome.warnings.push_back(describe(model, status, frame_context(frame, times[f])));
    if (std::isfinite(status.solve.condition_estimate))
      outcome.max_condition_estimate =
          std::max(outcome.max_condition_estimate, status.solve.condition_estimate);
    std::copy(data.row.begin(), data.row.end(),
              run.values.begin() + static_cast<std::ptrdiff_t>(f * width));
  }
}

}  // namespace

RunResult run_frames(const Model& model, const std::vector<double>& times,
                     const RunOptions& options) {
  RunResult run;
  run.model_name = model.name;
  run.schema = model.schema;
  run.body_weight_N = options.body_weight_N;
  run.frames = times.size();
  if (!options.audit) {
    // Blocks of consecutive frames; parallel_for rethrows the lowest failing block's error, and a
    // block stops at its first failure, so the error names the first failing frame of the run.
    constexpr std::size_t kFramesPerBlock = 4096;
    const std::size_t blocks = (times.size() + kFramesPerBlock - 1) / kFramesPerBlock;
    run.values.resize(times.size() * model.schema.columns.size());
    std::vector<BlockOutcome> outcomes(blocks);
    parallel_for(blocks, options.threads, [&](std::size_t b) {
      solve_block(model, times, b * kFramesPerBlock,
                  std::min(times.size(), (b + 1) * kFramesPerBlock), options, run, outcomes[b]);
    });
    for (BlockOutcome& o : outcomes) {
      for (std::string& w : o.warnings) run.warnings.push_back(std::move(w));
      run.max_condition_estimate = std::max(run.max_condition_estimate, o.max_condition_estimate);
    }
    return run;
  }
  run.values.reserve(times.size() * model.schema.columns.size());
  add_audit_header(run);
  for (int b = 0; b < model.kane.body_count(); ++b)
    run.audit_body_names.push_back(model.kane.body_name(kane::BodyId{b}));
  Data data(model);
  std::vector<kane::ResolvedLoad> resolved;
  std::map<std::string, int> load_ids;
  for (std::size_t f = 0; f < times.size(); ++f) {
    const int frame = static_cast<int>(f);
    const FrameStatus& status = solve_frame(model, data, times[f], options.solve);
    if (!status.ok()) throw NumericalError(describe(model, status, frame_context(frame, times[f])));
    if (status.ill_conditioned())
      run.warnings.push_back(describe(model, status, frame_context(frame, times[f])));
    if (std::isfinite(status.solve.condition_estimate))
      run.max_condition_estimate =
          std::max(run.max_condition_estimate, status.solve.condition_estimate);
    run.values.insert(run.values.end(), data.row.begin(), data.row.end());
    add_audit_rows(model, data, frame, times[f], resolved, load_ids, run);
  }
  return run;
}

}  // namespace jointload::model
