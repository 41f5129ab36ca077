#include "model/run_result.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "common/parallel.hpp"

namespace jointload::model {

std::vector<double> RunResult::column(const std::string& name) const {
  const int c = schema.find(name);
  if (c < 0) {
    std::string available;
    for (const OutputColumn& col : schema.columns)
      available += (available.empty() ? "" : ", ") + col.name;
    throw InputError("'" + name + "': no such column in the " + model_name +
                     " results (columns: " + available + ")");
  }
  const OutputColumn& col = schema.columns[static_cast<std::size_t>(c)];
  const bool normalised = name != col.name;
  if (normalised && !(body_weight_N > 0.0))
    throw InputError("'" + name + "': the run has no body weight to normalise by");
  std::vector<double> out(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const double v = value(f, static_cast<std::size_t>(c));
    out[f] = normalised ? v / body_weight_N : v;
  }
  return out;
}

NumericTable RunResult::table() const {
  NumericTable t;
  const bool normalise = body_weight_N > 0.0;
  std::vector<std::size_t> normalised;
  for (std::size_t c = 0; c < schema.columns.size(); ++c) {
    t.columns.push_back(schema.columns[c].name);
    if (normalise && schema.columns[c].normalise != Normalisation::None) normalised.push_back(c);
  }
  for (const std::size_t c : normalised) t.columns.push_back(schema.columns[c].normalised_name());
  const std::size_t width = schema.columns.size();
  const std::size_t table_width = t.columns.size();
  t.rows.resize(frames);
  // Rows are built in blocks on every core (a long run has 100,000 of them); each row is a pure
  // function of its frame, so the table is the same whatever the thread count.
  constexpr std::size_t kRowsPerBlock = 4096;
  parallel_for((frames + kRowsPerBlock - 1) / kRowsPerBlock, 0, [&](std::size_t b) {
    const std::size_t last = std::min(frames, (b + 1) * kRowsPerBlock);
    for (std::size_t f = b * kRowsPerBlock; f < last; ++f) {
      std::vector<double>& row = t.rows[f];
      row.reserve(table_width);
      row.assign(values.begin() + static_cast<std::ptrdiff_t>(f * width),
                 values.begin() + static_cast<std::ptrdiff_t>((f + 1) * width));
      for (const std::size_t c : normalised) row.push_back(row[c] / body_weight_N);
    }
  });
  return t;
}

}  // namespace jointload::model
