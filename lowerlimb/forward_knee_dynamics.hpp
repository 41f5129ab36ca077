#pragma once
// Equations of motion of the 2-D forward knee model as a Newmark system for kane/newmark.hpp
// (conventions: lowerlimb/forward_knee_model.hpp). Dynamic coordinates q = (x0, y0, alpha);
// algebraic unknowns lambda = (xc, x'c, N). Residual rows (report eq. 88-90, 14, 36):
//   0: M x0''    - Fe_x - N m_x - sum F_jx
//   1: M y0''    - Fe_y - N m_y - sum F_jy
//   2: Iz alpha'' - Me - (T rho'_C) x (N m) - sum (T rho'_j) x F_j
//   3: x0 + (T rho'_C)_x - xc          (compatibility, rho'_C = (x'c, f2(x'c)))
//   4: y0 + (T rho'_C)_y - f1(xc)
//   5: sin a (1 + P Q) - cos a (P - Q) (colinear normals)
// Separated (free flight, unilateral contact with separation, lowerlimb/forward_run.hpp): N = 0
// and lambda[2] is the gap g >= 0 along the femur's outward normal m between the closest points
// instead: rows 3-4 become r0 + T rho'_C - (xc, f1(xc)) - g m = 0 and row 5 is unchanged, so
// (xc, x'c) stay the points with colinear normals (the contact-to-be) and g their distance.
// JNTMDL iterates 22 unknowns (adding insertion coordinates, normals, surface heights and
// slopes as auxiliary variables); eliminating them gives exactly this 6 x 6 system.
#include <ceres/jet.h>
#include <Eigen/Dense>

#include <cmath>

#include "lowerlimb/forward_knee_model.hpp"
#include "lowerlimb/forward_pulse.hpp"

namespace jointload::lowerlimb {

// sin and cos of one angle with one libm sincos (Jets: both derivatives from the same pair).
inline void sin_cos(double x, double& s, double& c) { ::sincos(x, &s, &c); }
template <int N>
void sin_cos(const ceres::Jet<double, N>& x, ceres::Jet<double, N>& s, ceres::Jet<double, N>& c) {
  double sv, cv;
  ::sincos(x.a, &sv, &cv);
  s = ceres::Jet<double, N>(sv, cv * x.v);
  c = ceres::Jet<double, N>(cv, -sv * x.v);
}

struct KneeContactSystem {
  static constexpr int kDynamic = 3;
  static constexpr int kAlgebraic = 3;
  enum Unknown { kX0 = 0, kY0 = 1, kAlpha = 2, kXc = 3, kXpc = 4, kNormal = 5 };

  const ForwardKneeModel* model = nullptr;
  const LoadPulse* pulse = nullptr;
  bool separated = false;  // lambda[2]: contact force N (false) or gap g (true)

  template <class T>
  void residual(const Eigen::Matrix<T, 3, 1>& q, const Eigen::Matrix<T, 3, 1>& /*qd*/,
                const Eigen::Matrix<T, 3, 1>& qdd, const Eigen::Matrix<T, 3, 1>& lambda, double t,
                Eigen::Matrix<T, 6, 1>& r) const {
    using std::sqrt;
    const T& x0 = q[0];
    const T& y0 = q[1];
    const T& alpha = q[2];
    const T& xc = lambda[0];
    const T& xpc = lambda[1];
    const T normal = separated ? T(0.0) : lambda[2];
    const T gap = separated ? lambda[2] : T(0.0);
    T s, c;
    sin_cos(alpha, s, c);

    const T f1 = model->femur_profile.value(xc);
    const T p = model->femur_profile.slope(xc);
    const T f2 = model->tibia_profile.value(xpc);
    const T qs = model->tibia_profile.slope(xpc);
    const T arm_cx = c * xpc - s * f2;  // T rho'_C
    const T arm_cy = s * xpc + c * f2;
    const T inv_norm = T(1.0) / sqrt(T(1.0) + p * p);
    const T contact_x = -normal * p * inv_norm;  // N m
    const T contact_y = normal * inv_norm;

    T sum_fx = T(0.0), sum_fy = T(0.0), sum_moment = T(0.0);
    for (const LigamentSpring& spring : model->ligaments) {
      const T arm_x = c * spring.tibia_insertion.x() - s * spring.tibia_insertion.y();
      const T arm_y = s * spring.tibia_insertion.x() + c * spring.tibia_insertion.y();
      const Eigen::Matrix<T, 2, 1> insertion(x0 + arm_x, y0 + arm_y);
      T length;
      const Eigen::Matrix<T, 2, 1> force = ligament_force(spring, insertion, length);
      sum_fx += force.x();
      sum_fy += force.y();
      sum_moment += arm_x * force.y() - arm_y * force.x();
    }
    const double shape = pulse->shape_at(t);  // once: force and moment share it
    const double push = pulse->amplitude_N * shape;
    const Eigen::Matrix<T, 2, 1> applied(-push * c, -push * s);  // LoadPulse::force

    r[0] = model->tibia_mass_kg * qdd[0] - applied.x() - contact_x - sum_fx;
    r[1] = model->tibia_mass_kg * qdd[1] - applied.y() - contact_y - sum_fy;
    r[2] = model->tibia_inertia_kgm2 * qdd[2] - pulse->moment_Nm * shape -
           (arm_cx * contact_y - arm_cy * contact_x) - sum_moment;
    r[3] = x0 + arm_cx - xc + gap * p * inv_norm;
    r[4] = y0 + arm_cy - f1 - gap * inv_norm;
    r[5] = s * (T(1.0) + p * qs) - c * (p - qs);
  }

  // Typical magnitudes: floors of the relative increment test and units of the residual test.
  // The constraint rows (3-5) are index 3: their scale is far below rounding so that they are
  // always solved to rounding (see kane/newmark.hpp; otherwise N oscillates step to step).
  Eigen::Matrix<double, 6, 1> unknown_scale() const {
    return (Eigen::Matrix<double, 6, 1>() << 0.01, 0.01, 0.01, 1e-3, 1e-3, 1.0).finished();
  }
  Eigen::Matrix<double, 6, 1> residual_scale() const {
    return (Eigen::Matrix<double, 6, 1>() << 1e-3, 1e-3, 1e-4, 1e-15, 1e-15, 1e-15).finished();
  }
};

}  // namespace jointload::lowerlimb
