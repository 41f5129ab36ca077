#include "numerics/generalized_alpha.hpp"

#include <stdexcept>

namespace jointload::numerics {

GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0))
    throw std::invalid_argument("generalized-alpha: rho_inf must be in [0, 1]");
  GeneralizedAlphaParameters p;
  p.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  p.alpha_f = rho_inf / (rho_inf + 1.0);
  p.gamma = 0.5 + p.alpha_f - p.alpha_m;
  p.beta = 0.25 * (p.gamma + 0.5) * (p.gamma + 0.5);
  return p;
}

}  // namespace jointload::numerics
