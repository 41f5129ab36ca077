#include "model/load_history.hpp"

#include <algorithm>
#include <cmath>

namespace jointload::model {

Eigen::Vector3d LoadHistory::operator()(double t) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Pulse: {
      if (t < start_s || t > start_s + duration_s) return Eigen::Vector3d::Zero();
      const double x = (t - start_s) / duration_s;
      switch (shape) {
        case PulseShape::Rectangular:
          return value;
        case PulseShape::HalfSine:
          return std::sin(M_PI * x) * value;
        case PulseShape::Haversine:
          return 0.5 * (1.0 - std::cos(2.0 * M_PI * x)) * value;
      }
      return value;
    }
    case Kind::Table: {
      if (t <= times_s.front()) return values.front();
      if (t >= times_s.back()) return values.back();
      const std::size_t i = static_cast<std::size_t>(
          std::upper_bound(times_s.begin(), times_s.end(), t) - times_s.begin());
      const double w = (t - times_s[i - 1]) / (times_s[i] - times_s[i - 1]);
      return (1.0 - w) * values[i - 1] + w * values[i];
    }
  }
  return value;
}

}  // namespace jointload::model
