#pragma once
// The load of the forward knee model (conventions: lowerlimb/forward_knee_model.hpp): a force
// P(t) perpendicular to the tibial long axis through the tibial centre of mass, along -x'
// (JNTMDL: Fe = P (cos(alpha - pi), sin(alpha - pi))), plus an optional moment Me(t) about +z
// with the same time shape. Report eq. 107-108:
//   rectangular:               P = A [H(t) - H(t - t0)]
//   exponentially decaying sine: P = A exp(-4.73 (t/t0)^2) sin(pi t/t0) for 0 <= t <= t0, else 0.
// Sampling of the rectangle at the time grid: P(0) = 0 and P = A for 0 < t <= t0 (JNTMDL applies
// the force from the first step on). The trapezoidal rule therefore sees a ramp over the first
// step and over the step after t0, i.e. the pulse shifted by dt/2: the rectangular response is
// first order in dt at its edges, the (continuous) sine pulse keeps second order.
#include <Eigen/Dense>

#include <cmath>

namespace jointload::lowerlimb {

enum class PulseShape { Rectangular, DecayingSine };
const char* pulse_shape_name(PulseShape shape);  // "rect" | "sine"

struct LoadPulse {
  PulseShape shape = PulseShape::Rectangular;
  double amplitude_N = 0.0;  // A
  double duration_s = 0.0;   // t0
  double moment_Nm = 0.0;    // moment amplitude (same time shape), + counter-clockwise

  // Unit time shape s(t): P(t) = A s(t), Me(t) = moment s(t).
  double shape_at(double t) const;

  // Applied force on the tibia in the femur frame at orientation alpha.
  template <class T>
  Eigen::Matrix<T, 2, 1> force(double t, const T& alpha) const {
    using std::cos;
    using std::sin;
    const double p = amplitude_N * shape_at(t);
    return Eigen::Matrix<T, 2, 1>(-p * cos(alpha), -p * sin(alpha));
  }
  double moment(double t) const { return moment_Nm * shape_at(t); }
};

}  // namespace jointload::lowerlimb
