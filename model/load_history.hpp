#pragma once
// A known load of a forward model as a function of time (`applied_loads:` of a description,
// model/forward_compile.hpp): three components [N or N m] in ground or body axes.
//   constant     f(t) = value
//   pulse        f(t) = peak * s((t - start) / duration) for start <= t <= start + duration,
//                else 0; shape s(x): rectangular 1, half_sine sin(pi x), haversine
//                (1 - cos(2 pi x)) / 2 (continuous with its slope, kindest to an integrator)
//   table        piecewise linear through (time_i, value_i), times strictly increasing; held at
//                the first and last values outside the table
#include <vector>

#include <Eigen/Core>

namespace jointload::model {

enum class PulseShape { Rectangular, HalfSine, Haversine };

struct LoadHistory {
  enum class Kind { Constant, Pulse, Table } kind = Kind::Constant;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  // constant; pulse: the peak
  PulseShape shape = PulseShape::Rectangular;
  double start_s = 0.0, duration_s = 0.0;  // pulse
  std::vector<double> times_s;             // table
  std::vector<Eigen::Vector3d> values;     // table

  Eigen::Vector3d operator()(double t) const;
};

}  // namespace jointload::model
