#pragma once
// Time response of the forward knee model (conventions: lowerlimb/forward_knee_model.hpp) and the
// report's parameter sweep. A run integrates with numerics::newmark_step at the case's dt from the
// start pose at rest until the stop rule; every recorded row is a converged step. Energies
// (report pp. 106, 127): internal = sum k (L - l)^3 / 3 + Iz alpha'^2 / 2 + M |r0'|^2 / 2;
// external = work of the applied force and moment, integrated with the trapezoidal rule the
// integrator itself uses, W += (Fe_k + Fe_k+1)/2 . (r0_k+1 - r0_k) + (Me_k + Me_k+1)/2 (a_k+1 -
// a_k). Drift = 100 |internal - internal(t = 0) + lost - external| / external (%), over the steps
// where external > 0; lost = the kinetic energy taken by impacts (contact: separating, else 0);
// internal(t = 0) is 0 but for pre-strained ligaments (forward_knee_static.hpp).
//
// Separation (case `contact: separating`, forward_impact.hpp): when N would go below 0 the step is
// shortened to the instant N = 0 (Illinois root finding on the step length; that state is a row),
// and the tibia flies free (KneeContactSystem::separated: N = 0, the gap g is the unknown) under
// its ligaments and the load, still with the Newmark rule. When g would go below 0 the step is
// shortened to g = 0 (a row, before the impact), the impulse of the impact law is applied, and a
// plastic (captured) impact closes the contact again with consistent accelerations and N from the
// acceleration-level constraint G qdd + qd' H qd = 0 (H, the gap's Hessian, by central differences
// of the closest-point solution along qd); if that N would pull, the flight goes on. The run then
// returns to the time grid. Event rows lie off the grid; t_s says where. Extra columns with
// separation: gap_m (0 in contact) and energy_lost_J (cumulative).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "lowerlimb/forward_case.hpp"

namespace jointload::lowerlimb {

enum class ForwardStop {
  TurningPoint,      // flexion started to grow again (JNTMDL's stop)
  EndTime,           // reached end_time_s
  Hyperextension,    // flexion fell below -hyperextension_limit_deg (recorded)
  ContactWouldPull,  // unilateral contact: N < 0 at the next step (not recorded)
  SolverFailure,     // Newton-Raphson failed even after step halving (not recorded)
};
const char* stop_name(ForwardStop stop);  // turning_point | end_time | contact_would_pull | ...

struct ForwardSummary {
  ForwardStop stop = ForwardStop::EndTime;
  double end_time_s = 0.0;      // time of the last recorded row
  double turning_time_s = 0.0;  // = end_time_s when stop == TurningPoint, else NaN
  double start_flexion_deg = 0.0;
  double min_flexion_deg = 0.0;  // maximum extension reached
  std::array<double, kLigamentCount> peak_ligament_N{};
  double peak_contact_N = 0.0;
  double min_contact_N = 0.0;
  double max_drift_pct = 0.0;
  // Per step (substeps summed): corrections (Newton iterations and chord corrections with a
  // reused Newton matrix, numerics/newmark.hpp) and, among them, Jacobian factorisations.
  double mean_iterations = 0.0;
  double mean_jacobians = 0.0;
  int steps = 0;
  int halved_steps = 0;  // steps that needed halving
  // Separation only:
  int lift_offs = 0;
  int impacts = 0;
  double energy_lost_J = 0.0;  // by the impacts
  double max_gap_m = 0.0;
  double flight_time_s = 0.0;  // total time separated
};

struct ForwardRun {
  NumericTable table;  // forward.csv columns (forward_columns()), first row = start pose at t = 0
  // t_s, len_MC_m, len_LC_m, len_AC_m, len_PC_m per row of `table`; only with
  // ForwardCase::record_ligament_lengths (else the columns and no rows).
  NumericTable ligament_lengths;
  ForwardSummary summary;
  std::string message;  // why the run stopped early (ContactWouldPull / SolverFailure), with state
  std::vector<ImpactRecord> impacts;  // contact: separating, in time order
  bool ok() const {
    return summary.stop == ForwardStop::TurningPoint || summary.stop == ForwardStop::EndTime ||
           summary.stop == ForwardStop::Hyperextension;
  }
};

const std::vector<std::string>& forward_columns();
// forward_columns() + gap_m, energy_lost_J: the table of a run with separation.
const std::vector<std::string>& forward_columns_with_separation();

// Integrates one case. Thread-safe (no globals); numerical trouble is reported in the result.
// Throws InputError only for an invalid case.
ForwardRun run_forward(const ForwardCase& forward_case);

// The report's 30 cases: shape (rect, sine) x A (20, 60, 100, 140, 180 N) x t0 (0.05, 0.10,
// 0.15 s), each with the base case's model, solver and stop settings.
struct SweepEntry {
  PulseShape shape;
  double amplitude_N;
  double duration_s;
  ForwardSummary summary;
  std::string message;
};
struct ForwardSweep {
  std::vector<SweepEntry> entries;
  NumericTable table;  // sweep_columns(); shape coded 0 = rect, 1 = sine in "shape_code";
                       // turning_time_s is NaN where another stop rule ended the run
};
const std::vector<std::string>& sweep_columns();
// `threads` <= 1 runs serially; progress (may be empty) is called once per finished case, under
// a lock, with the number finished so far.
ForwardSweep run_sweep(const ForwardCase& base, int threads,
                       const std::function<void(const SweepEntry&, int done, int total)>& progress);

}  // namespace jointload::lowerlimb
