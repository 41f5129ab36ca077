// `jointload compare SIM.csv EXPERIMENT.csv`: per-component RMS errors between a simulation and
// an experiment, as Rahman 2013 Table 4.1 (eq. 3-4: RMS = sqrt(sum (x_exp - x_sim)^2 / n)).
//
// Times: the experiment's samples inside the simulation's time range are the common times; the
// simulation is linearly interpolated to them (its times must increase). Components: every column
// both files have except the time column (or those named by --columns). Optional --butterworth
// FC: the experiment's columns are low-passed first by a zero-lag 2nd-order Butterworth at FC Hz
// (Rahman filtered the triceps load cell at 4 Hz; numerics/butterworth.hpp), which needs uniformly
// sampled experiment times. Output: CSV "component,n,rms" (units: the column's own) on stdout or
// into -o FILE.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "numerics/butterworth.hpp"

namespace jointload::app {
namespace {

struct CompareOptions {
  std::string simulation, experiment, output;
  std::string time_column = "t_s";
  std::vector<std::string> columns;
  double butterworth_hz = 0.0;
};

std::vector<double> increasing_times(const Table& t, const std::string& column) {
  const std::vector<double> times = t.numbers(column);
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1]))
      throw InputError(t.source + ":" + std::to_string(t.line_numbers[i]) + ": '" + column +
                       "' does not increase");
  if (times.size() < 2) throw InputError(t.source + ": fewer than two rows");
  return times;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  if (upper == x.begin()) return y.front();
  if (upper == x.end()) return y.back();
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return (1.0 - w) * y[i - 1] + w * y[i];
}

void run(const CompareOptions& o) {
  const Table sim = read_csv(o.simulation), exp = read_csv(o.experiment);
  const std::vector<double> ts = increasing_times(sim, o.time_column);
  const std::vector<double> te = increasing_times(exp, o.time_column);
  std::vector<std::size_t> common;
  for (std::size_t i = 0; i < te.size(); ++i)
    if (te[i] >= ts.front() - 1e-12 && te[i] <= ts.back() + 1e-12) common.push_back(i);
  if (common.empty())
    throw InputError("compare: no experiment time lies inside the simulation's " +
                     format_number(ts.front()) + " .. " + format_number(ts.back()) + " s");
  std::vector<std::string> columns = o.columns;
  if (columns.empty())
    for (const std::string& c : exp.columns)
      if (c != o.time_column && sim.has_column(c)) columns.push_back(c);
  if (columns.empty()) throw InputError("compare: the two files share no column besides time");
  numerics::ZeroLagLowPass spec;
  if (o.butterworth_hz > 0.0) {
    const double dt = (te.back() - te.front()) / static_cast<double>(te.size() - 1);
    for (std::size_t i = 1; i < te.size(); ++i)
      if (std::abs(te[i] - te[i - 1] - dt) > 1e-6 * dt)
        throw InputError(exp.source + ":" + std::to_string(exp.line_numbers[i]) +
                         ": --butterworth needs uniformly sampled experiment times");
    spec.cutoff_hz = o.butterworth_hz;
    spec.sample_rate_hz = 1.0 / dt;
    spec.order = 2;
    if (!(o.butterworth_hz < 0.5 * spec.sample_rate_hz))
      throw InputError("compare: --butterworth must be below half the sampling rate (" +
                       format_number(0.5 * spec.sample_rate_hz) + " Hz)");
  }
  std::ostringstream text;
  text << "component,n,rms\n";
  for (const std::string& c : columns) {
    sim.require_column(c);
    std::vector<double> measured = exp.numbers(c);
    if (o.butterworth_hz > 0.0) numerics::ZeroLagFilter(spec).apply(measured);
    const std::vector<double> simulated = sim.numbers(c);
    double sum = 0.0;
    for (std::size_t i : common) {
      const double d = measured[i] - interpolate(ts, simulated, te[i]);
      sum += d * d;
    }
    text << c << ',' << common.size() << ','
         << format_number(std::sqrt(sum / static_cast<double>(common.size()))) << '\n';
  }
  if (o.output.empty()) {
    std::cout << text.str();
    return;
  }
  refuse_output_over_input(o.output, o.simulation);
  refuse_output_over_input(o.output, o.experiment);
  AtomicFile file(o.output);
  file.stream() << text.str();
  file.commit();
}

void setup(CLI::App& command) {
  auto options = std::make_shared<CompareOptions>();
  command.add_option("simulation", options->simulation, "simulated table (CSV, e.g. elbow.csv)")
      ->required();
  command
      .add_option("experiment", options->experiment,
                  "measured table (CSV with the same column names for the compared components)")
      ->required();
  command.add_option("--time-column", options->time_column, "time column of both files (t_s)");
  command
      .add_option("--columns", options->columns,
                  "components to compare (default: every shared column)")
      ->delimiter(',');
  command
      .add_option("--butterworth", options->butterworth_hz,
                  "low-pass the experiment first: zero-lag 2nd-order Butterworth at this cut-off, "
                  "Hz (Rahman: 4 Hz on the triceps signal)")
      ->check(CLI::PositiveNumber);
  command.add_option("-o,--output", options->output,
                     "write the CSV (component,n,rms) here instead of stdout");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "compare", "RMS error per component between a simulation and an experiment (Rahman 2013)", 46,
    &setup);

}  // namespace
}  // namespace jointload::app
