#pragma once
// A predicted knee force against a measured one (an instrumented implant's), over given time
// intervals (the stance phases): the measured series is interpolated linearly at the predicted
// frame times inside each interval (frames outside the measured span are left out), then
//   RMS error  = sqrt(mean((pred - meas)^2)) / body weight                [BW]
//   peak error = (max pred - max meas) / max meas x 100                   [%]
//   R^2        = squared Pearson correlation of pred and meas             (shape, not offset)
// The measured-force file (the format `jointload etibia` writes): CSV with `time_s`, `total_N`
// and optionally `medial_N`, `lateral_N`, newtons, positive compressive, on the trial's clock.
#include <string>
#include <vector>

namespace jointload::report {

struct MeasuredForce {
  std::string source;
  std::vector<double> time_s, total_N, medial_N, lateral_N;  // medial/lateral may be empty
};

// Errors name the file, line and column (missing time_s/total_N, non-increasing time, NaN).
MeasuredForce read_measured_force(const std::string& path);

struct ForceAgreement {
  double start_s = 0.0, end_s = 0.0;
  int frames = 0;
  double rms_error_bw = 0.0;
  double peak_predicted_bw = 0.0, peak_measured_bw = 0.0;
  double peak_error_percent = 0.0;
  double r_squared = 0.0;
};

// The measured total force at each predicted time (NaN outside its span); the second form for
// any measured series on measured.time_s (medial_N, lateral_N).
std::vector<double> measured_at(const MeasuredForce& measured, const std::vector<double>& times);
std::vector<double> measured_at(const MeasuredForce& measured, const std::vector<double>& series,
                                const std::vector<double>& times);

// One agreement per interval [start, end]; an interval with fewer than 3 compared frames is an
// InputError naming the measured file.
ForceAgreement compare_force(const std::vector<double>& times,
                             const std::vector<double>& predicted_N,
                             const std::vector<double>& measured_N, double start_s, double end_s,
                             double body_weight_N, const std::string& measured_source);

}  // namespace jointload::report
