#pragma once
// A run of the forward knee model as data (conventions: lowerlimb/forward_knee_model.hpp): the
// model, the starting contact points, the load pulse, the contact mode, the integrator settings
// and the stop rule, read from a case YAML (bundled default: data/forward/default_case.yaml).
#include <limits>
#include <string>

#include "lowerlimb/forward_impact.hpp"
#include "lowerlimb/forward_knee_model.hpp"
#include "lowerlimb/forward_pulse.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {

// The report's tibial x'^2 coefficient: JNTMDL's value (reproduces the published start pose) and
// the one printed in eq. 87 (gives x0 = -20.17 cm, y0 = 17.47 cm, alpha = 234.86 deg instead).
inline constexpr double kTibiaX2CoefficientListing = 1.0973446;
inline constexpr double kTibiaX2CoefficientPrinted = 1.073446;

enum class StopRule {
  TurningPoint,  // JNTMDL: stop once t >= after_s and the flexion angle grows again
  EndTime,       // run to end_time_s
};

enum class Integrator {
  Newmark,           // the report's constant-average-acceleration rule (no numerical damping)
  GeneralizedAlpha,  // numerics::generalized_alpha(rho_infinity)
  Hht,               // numerics::hht_alpha(hht_alpha)
};

struct ForwardCase {
  std::string source;      // file the case came from (messages)
  ForwardKneeModel model;  // slack lengths are set by run_forward from the start pose
  double initial_xc_m = -0.042;
  double initial_xpc_m = 0.025;
  LoadPulse pulse;
  bool unilateral_contact = false;  // the contact cannot pull (N < 0): stop, or separate
  // With unilateral_contact (YAML `contact: separating`): instead of stopping, the tibia flies
  // free when the contact would pull and re-contacts by `impact` (forward_impact.hpp).
  bool separation = false;
  ImpactModel impact;
  double dt_s = 1e-4;
  numerics::NewmarkOptions newton;              // tolerances and the integrator's parameters
  Integrator integrator = Integrator::Newmark;  // what set newton's beta, gamma, alpha_m, alpha_f
  double rho_infinity = 1.0;                    // GeneralizedAlpha
  double hht_alpha = 0.0;                       // Hht
  StopRule stop_rule = StopRule::TurningPoint;
  double turning_point_after_s = 0.05;
  double end_time_s = 2.0;  // EndTime: the end; TurningPoint: a cap (stop reason "end_time")
  // Optional (NaN = none): stop once the flexion angle falls below -limit (hyperextension). The
  // report allowed "up to 6 deg of hyperextension ... for illustrative purposes" (p. 118).
  double hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();
  // Programmatic only (no YAML key): also fill ForwardRun::ligament_lengths, a second table per
  // step that no output file uses (off: one allocation a step less).
  bool record_ligament_lengths = false;
};

// Reads a case YAML; every missing or malformed field is an InputError naming the file, the line
// and the field (e.g. "case.yaml:12: 'load.amplitude_N': expected a number").
ForwardCase read_forward_case(const std::string& path);

// The bundled default case (data_dir()/forward/default_case.yaml).
std::string default_forward_case_path();

// Throws InputError (naming `source`) when a value is out of range (dt <= 0, mass <= 0, ...).
void validate(const ForwardCase& forward_case);

}  // namespace jointload::lowerlimb
