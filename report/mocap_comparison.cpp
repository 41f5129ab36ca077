#include "report/mocap_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"

namespace jointload::report {

MeasuredForce read_measured_force(const std::string& path) {
  const Table table = read_csv(path);
  MeasuredForce m;
  m.source = path;
  m.time_s = table.numbers("time_s");
  m.total_N = table.numbers("total_N");
  if (table.has_column("medial_N")) m.medial_N = table.numbers("medial_N");
  if (table.has_column("lateral_N")) m.lateral_N = table.numbers("lateral_N");
  const int time_column = table.require_column("time_s");
  for (std::size_t r = 1; r < m.time_s.size(); ++r)
    if (!(m.time_s[r] > m.time_s[r - 1]))
      throw InputError(location(path, table.line_numbers[r], table.columns[time_column]) +
                       "times must increase strictly (" + format_number(m.time_s[r - 1]) +
                       " then " + format_number(m.time_s[r]) + ")");
  if (m.time_s.size() < 2) throw InputError(location(path) + "a measured force needs 2 rows");
  return m;
}

std::vector<double> measured_at(const MeasuredForce& measured, const std::vector<double>& times) {
  return measured_at(measured, measured.total_N, times);
}

std::vector<double> measured_at(const MeasuredForce& measured, const std::vector<double>& series,
                                const std::vector<double>& times) {
  std::vector<double> out(times.size(), std::numeric_limits<double>::quiet_NaN());
  const std::vector<double>& t = measured.time_s;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double x = times[i];
    if (x < t.front() || x > t.back()) continue;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
    if (k == t.size()) k = t.size() - 1;
    const std::size_t j = k - 1;
    const double w = (x - t[j]) / (t[k] - t[j]);
    out[i] = (1.0 - w) * series[j] + w * series[k];
  }
  return out;
}

ForceAgreement compare_force(const std::vector<double>& times,
                             const std::vector<double>& predicted_N,
                             const std::vector<double>& measured_N, double start_s, double end_s,
                             double body_weight_N, const std::string& measured_source) {
  ForceAgreement a;
  a.start_s = start_s;
  a.end_s = end_s;
  double sum_sq = 0.0, sp = 0.0, sm = 0.0, spp = 0.0, smm = 0.0, spm = 0.0;
  double peak_p = -std::numeric_limits<double>::infinity(), peak_m = peak_p;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < start_s || times[i] > end_s || !std::isfinite(measured_N[i]) ||
        !std::isfinite(predicted_N[i]))
      continue;
    const double p = predicted_N[i], m = measured_N[i];
    ++a.frames;
    sum_sq += (p - m) * (p - m);
    sp += p;
    sm += m;
    spp += p * p;
    smm += m * m;
    spm += p * m;
    peak_p = std::max(peak_p, p);
    peak_m = std::max(peak_m, m);
  }
  if (a.frames < 3)
    throw InputError(location(measured_source) + "the measured force covers " +
                     std::to_string(a.frames) +
                     " analysed frames of the stance t = " + format_number(start_s) + " to " +
                     format_number(end_s) + " s (at least 3 needed): is it on the trial's clock?");
  const double n = a.frames;
  a.rms_error_bw = std::sqrt(sum_sq / n) / body_weight_N;
  a.peak_predicted_bw = peak_p / body_weight_N;
  a.peak_measured_bw = peak_m / body_weight_N;
  a.peak_error_percent = (peak_p - peak_m) / peak_m * 100.0;
  const double cov = spm / n - (sp / n) * (sm / n);
  const double vp = spp / n - (sp / n) * (sp / n), vm = smm / n - (sm / n) * (sm / n);
  a.r_squared = vp > 0 && vm > 0 ? cov * cov / (vp * vm) : 0.0;
  return a;
}

}  // namespace jointload::report
