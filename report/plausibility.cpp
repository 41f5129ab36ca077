#include "report/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "common/error.hpp"

namespace jointload::report {
namespace {

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// "row 12 (t = 0.11)": the first column names the frame.
std::string frame_text(const NumericTableView& table, std::size_t row) {
  std::string text = "row " + std::to_string(row + 1);
  if (!table.columns().empty() && std::isfinite(table.value(row, 0)))
    text += " (" + table.columns()[0] + " = " + format_number(table.value(row, 0)) + ")";
  return text;
}

}  // namespace

std::vector<std::string> run_warnings(const model::RunResult& run, const NumericTableView& loads,
                                      const PlausibilityLimits& limits) {
  std::vector<std::string> out;
  if (!run.warnings.empty())
    out.push_back(
        std::to_string(run.warnings.size()) + " of " + std::to_string(run.frames) +
        " frames ill-conditioned (largest condition estimate " +
        format_number(run.max_condition_estimate) +
        "; the loads there are sensitive to every input); first: " + run.warnings.front());
  std::string loads_text;
  int listed = 0, more = 0;
  for (std::size_t c = 0; c < loads.columns().size(); ++c) {
    const std::string& name = loads.columns()[c];
    if (!ends_with(name, "_bw") && !ends_with(name, "_bwm")) continue;
    std::size_t worst = 0;
    double largest = 0.0;
    for (std::size_t r = 0; r < loads.row_count(); ++r)
      if (std::abs(loads.value(r, c)) > largest) {
        largest = std::abs(loads.value(r, c));
        worst = r;
      }
    if (!(largest > limits.max_load_bw)) continue;
    if (listed == 3) {
      ++more;
      continue;
    }
    loads_text += std::string(listed++ ? ", " : "") + "'" + name + "' " +
                  format_number(loads.value(worst, c)) + " at " + frame_text(loads, worst);
  }
  if (listed > 0)
    out.push_back("implausible loads beyond " + format_number(limits.max_load_bw) +
                  " body weights: " + loads_text +
                  (more ? " and " + std::to_string(more) + " more columns" : std::string()));
  return out;
}

std::vector<std::string> fitted_range_warnings(const NumericTableView& loads, double fitted_min_deg,
                                               double fitted_max_deg) {
  if (!(fitted_min_deg < fitted_max_deg)) return {};
  const std::vector<std::string>& columns = loads.columns();
  const auto column = std::find(columns.begin(), columns.end(), "flexion_deg");
  if (column == columns.end()) return {};
  const std::size_t c = static_cast<std::size_t>(column - columns.begin());
  constexpr double kSlackDeg = 1e-6;  // the fit's end points themselves are inside
  std::size_t outside = 0, first = 0;
  double low = fitted_min_deg, high = fitted_max_deg;
  for (std::size_t r = 0; r < loads.row_count(); ++r) {
    const double flexion = loads.value(r, c);
    if (flexion >= fitted_min_deg - kSlackDeg && flexion <= fitted_max_deg + kSlackDeg) continue;
    if (outside++ == 0) first = r;
    low = std::min(low, flexion);
    high = std::max(high, flexion);
  }
  if (outside == 0) return {};
  return {
      std::to_string(outside) + " of " + std::to_string(loads.row_count()) +
      " frames have flexion outside the fitted range " + format_number(fitted_min_deg) + ".." +
      format_number(fitted_max_deg) + " deg (reaching " +
      format_number(low < fitted_min_deg ? low : high) +
      " deg): the fitted kinematics are extrapolated there; first: " + frame_text(loads, first)};
}

std::vector<std::string> forward_warnings(const lowerlimb::ForwardRun& run,
                                          const PlausibilityLimits& limits) {
  if (!(run.summary.max_drift_pct > limits.max_energy_drift_pct)) return {};
  return {"energy drift " + format_number(run.summary.max_drift_pct) +
          " % of the external work (> " + format_number(limits.max_energy_drift_pct) +
          " %): the time step is too coarse for this case or its parameters are implausible"};
}

std::vector<std::string> sweep_warnings(const lowerlimb::ForwardSweep& sweep,
                                        const PlausibilityLimits& limits) {
  std::size_t above = 0;
  double worst = 0.0;
  for (const lowerlimb::SweepEntry& e : sweep.entries)
    if (e.summary.max_drift_pct > limits.max_energy_drift_pct) {
      ++above;
      worst = std::max(worst, e.summary.max_drift_pct);
    }
  if (above == 0) return {};
  return {std::to_string(above) + " of " + std::to_string(sweep.entries.size()) +
          " pulses drift more than " + format_number(limits.max_energy_drift_pct) +
          " % of the external work (worst " + format_number(worst) + " %)"};
}

void handle_warnings(const std::vector<std::string>& warnings, bool strict, bool quiet,
                     std::ostream& err) {
  if (warnings.empty()) return;
  if (strict)
    throw NumericalError(warnings.front() +
                         (warnings.size() > 1
                              ? " (and " + std::to_string(warnings.size() - 1) + " more warnings)"
                              : std::string()) +
                         "; --strict makes warnings errors");
  if (quiet) return;
  for (const std::string& w : warnings) err << "jointload: warning: " << w << '\n';
}

}  // namespace jointload::report
