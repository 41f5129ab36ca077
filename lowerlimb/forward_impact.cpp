#include "lowerlimb/forward_impact.hpp"

#include "forces/contact_law.hpp"

namespace jointload::lowerlimb {

const char* impact_law_name(ImpactLaw law) {
  return law == ImpactLaw::Restitution ? "restitution" : "hunt_crossley";
}

double ImpactModel::restitution_at(double approach_speed_m_per_s) const {
  if (!(approach_speed_m_per_s >= capture_speed_m_per_s)) return 0.0;
  if (law == ImpactLaw::Restitution) return restitution;
  return forces::hunt_crossley_restitution(hunt_crossley_alpha_s_per_m, approach_speed_m_per_s);
}

}  // namespace jointload::lowerlimb
