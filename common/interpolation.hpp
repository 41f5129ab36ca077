#pragma once
// Piecewise-linear interpolation of sampled curves (resampling onto a common grid).
#include <algorithm>
#include <vector>

namespace jointload {

// y(x) at xq by linear interpolation; x strictly increasing. Outside [x.front(), x.back()] the
// end value is held (callers choose grids inside the sampled range).
inline double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y,
                                 double xq) {
  const auto upper = std::upper_bound(x.begin(), x.end(), xq);
  if (upper == x.begin()) return y.front();
  if (upper == x.end()) return y.back();
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  const double w = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return (1.0 - w) * y[i - 1] + w * y[i];
}

}  // namespace jointload
