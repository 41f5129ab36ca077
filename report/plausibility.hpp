#pragma once
// Results that are computed but physically doubtful, checked in one place for `jointload inverse`,
// `kane` and `forward` (issue 16). Each kind of doubt is one warning line, however many frames
// show it; `--strict` turns the first into an error (NumericalError), otherwise the lines are
// printed once each on stderr and listed in report.md.
//
//   kind                         limit (PlausibilityLimits)      applies to
//   flexion outside the range    fitted range of the kinematics   inverse (extrapolated fits)
//   implausible load             |*_bw| > 20 BW                   inverse, kane (with BW)
//   ill-conditioned frames       condition estimate > 1e8         inverse, kane
//   (kane::SolveOptions) energy drift                 > 1 % of the external work       forward
// The limits are deliberately wide: 20 BW is about three times the largest knee force measured
// in vivo (instrumented implants, Bergmann et al.: up to ~6 BW in stumbling), 1 % drift is ten
// times what the report's step gives.
#include <iosfwd>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "lowerlimb/forward_run.hpp"
#include "model/run_result.hpp"

namespace jointload::report {

struct PlausibilityLimits {
  double max_load_bw = 20.0;
  double max_energy_drift_pct = 1.0;
};

// Ill-conditioned frames (model::RunResult::warnings, one per frame) in one line, and every *_bw
// / *_bwm column whose magnitude exceeds the limit in one line.
std::vector<std::string> run_warnings(const model::RunResult& run, const NumericTableView& loads,
                                      const PlausibilityLimits& limits = {});

// Frames whose flexion_deg lies outside [fitted_min_deg, fitted_max_deg] (the registered range the
// polynomials were fitted over): one line. Nothing when the range is unknown (min >= max).
std::vector<std::string> fitted_range_warnings(const NumericTableView& loads, double fitted_min_deg,
                                               double fitted_max_deg);

// A forward run's energy drift above the limit.
std::vector<std::string> forward_warnings(const lowerlimb::ForwardRun& run,
                                          const PlausibilityLimits& limits = {});

// The sweep's pulses whose energy drift is above the limit, in one line.
std::vector<std::string> sweep_warnings(const lowerlimb::ForwardSweep& sweep,
                                        const PlausibilityLimits& limits = {});

// strict: throws NumericalError with the first warning (and how many more there were). Otherwise
// prints each as "jointload: warning: ..." on `err` unless quiet.
void handle_warnings(const std::vector<std::string>& warnings, bool strict, bool quiet,
                     std::ostream& err);

}  // namespace jointload::report
