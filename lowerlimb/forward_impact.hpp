#pragma once
// Re-contact of the separated tibia in the forward knee model (conventions:
// lowerlimb/forward_knee_model.hpp; used by lowerlimb/forward_run.hpp with `contact: separating`).
//
// The articular contact is rigid (as in the report), so re-contact is an impact of two rigid
// bodies at one frictionless point: an impulse J along the femur's outward normal m at the
// contact point changes the tibia's velocity by M^-1 G^T J, where G = (m_x, m_y, (T rho'_C) x m)
// is the contact's normal row (the gap rate is G qd, M = diag(m, m, Iz)). The impact law gives
// the rebound: G qd+ = -e G qd- (Newton's coefficient of restitution e), hence
//   J = (1 + e) m_eff v,  m_eff = 1 / (G M^-1 G^T),  v = -G qd- > 0 the approach speed,
//   energy lost = (1 - e^2) m_eff v^2 / 2 (the only loss of the model; the flight is conservative).
// e comes either as a constant (law: restitution) or from Hunt & Crossley's (1975) compliant law
// at the impact speed (law: hunt_crossley, alpha in s/m; forces/contact_law.hpp gives the exact
// e(alpha v)): the compliant contact's whole impact, condensed into its velocity jump, which keeps
// the rigid model's surfaces and needs no contact stiffness. An approach slower than the capture
// speed ends plastic (e = 0): a rebounding sequence then ends in finite time (no Zeno chatter) and
// the contact is bilateral again. Choice: default e = 0 (cartilage on cartilage hardly rebounds;
// the plastic impact returns at once to the report's constrained motion).
#include <string>

namespace jointload::lowerlimb {

enum class ImpactLaw { Restitution, HuntCrossley };
const char* impact_law_name(ImpactLaw law);  // "restitution" | "hunt_crossley"

struct ImpactModel {
  ImpactLaw law = ImpactLaw::Restitution;
  double restitution = 0.0;                  // e in [0, 1] (law: restitution)
  double hunt_crossley_alpha_s_per_m = 0.0;  // alpha >= 0 (law: hunt_crossley)
  double capture_speed_m_per_s = 1e-3;       // slower approaches are plastic

  // e for an approach speed v > 0 (0 below the capture speed).
  double restitution_at(double approach_speed_m_per_s) const;
};

// One impact, for the run's record and the energy account.
struct ImpactRecord {
  double t_s = 0.0;
  double approach_speed_m_per_s = 0.0;  // -G qd before
  double rebound_speed_m_per_s = 0.0;   // G qd after (= e v)
  double effective_mass_kg = 0.0;       // 1 / (G M^-1 G^T)
  double restitution = 0.0;             // e used
  double energy_lost_J = 0.0;           // kinetic energy before - after (computed from the states)
  bool captured = false;                // contact closed again (bilateral until it would pull)
};

}  // namespace jointload::lowerlimb
