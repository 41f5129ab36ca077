#include "numerics/newmark.hpp"

#include <stdexcept>

namespace jointload::numerics {

const char* describe(StepStatus status) {
  switch (status) {
    case StepStatus::Converged:
      return "converged";
    case StepStatus::IterationLimit:
      return "Newton-Raphson reached its iteration limit without converging";
    case StepStatus::Singular:
      return "the Newton-Raphson matrix is singular";
    case StepStatus::NotFinite:
      return "the residual or its Jacobian is not finite";
  }
  return "unknown status";
}

NewmarkOptions generalized_alpha(double rho_infinity, NewmarkOptions base) {
  if (!(rho_infinity >= 0.0 && rho_infinity <= 1.0))
    throw std::invalid_argument("generalized-alpha spectral radius must be in [0, 1]");
  base.alpha_m = (2.0 * rho_infinity - 1.0) / (rho_infinity + 1.0);
  base.alpha_f = rho_infinity / (rho_infinity + 1.0);
  base.gamma = 0.5 + base.alpha_f - base.alpha_m;
  base.beta = 0.25 * (base.gamma + 0.5) * (base.gamma + 0.5);
  return base;
}

NewmarkOptions hht_alpha(double alpha, NewmarkOptions base) {
  if (!(alpha >= 0.0 && alpha <= 1.0 / 3.0))
    throw std::invalid_argument("HHT alpha must be in [0, 1/3]");
  base.alpha_m = 0.0;
  base.alpha_f = alpha;
  base.gamma = 0.5 + alpha;
  base.beta = 0.25 * (1.0 + alpha) * (1.0 + alpha);
  return base;
}

void validate(const NewmarkOptions& options) {
  if (!(options.beta > 0.0 && options.beta <= 1.0))
    throw std::invalid_argument("Newmark beta must be in (0, 1]");
  if (!(options.gamma >= 0.5 && options.gamma <= 1.5))
    throw std::invalid_argument("Newmark gamma must be in [1/2, 3/2]");
  if (!(options.alpha_f >= 0.0 && options.alpha_f <= 0.5))
    throw std::invalid_argument("generalized-alpha alpha_f must be in [0, 1/2]");
  if (!(options.alpha_m <= options.alpha_f && options.alpha_m >= -1.0))
    throw std::invalid_argument("generalized-alpha alpha_m must be in [-1, alpha_f]");
  if (!(options.increment_tolerance > 0.0))
    throw std::invalid_argument("increment tolerance must be > 0");
  if (!(options.residual_tolerance > 0.0))
    throw std::invalid_argument("residual tolerance must be > 0");
  if (options.max_iterations < 1) throw std::invalid_argument("iteration limit must be >= 1");
  if (options.max_halvings < 0) throw std::invalid_argument("step halvings must be >= 0");
}

}  // namespace jointload::numerics
