#pragma once
// Three-angle rotation sequences: direction-cosine matrices, angular velocity and angular
// acceleration. Templated on the scalar so that ceres::Jet (forward-mode derivatives) works.
//
// Conventions (written once here; everything else in kane/ points here):
//  - A is the fixed frame (usually ground N), B the rotated frame. R = R_AB maps B components to A
//    components: v_A = R * v_B. The columns of R are B's unit vectors b1, b2, b3 in A components.
//  - Axis numbers 1, 2, 3 are called X, Y, Z in the enum.
//  - Body-fixed a-b-c with angles (q1, q2, q3): rotate q1 about a, then q2 about the once-rotated
//    b, then q3 about the twice-rotated c: R = R_a(q1) R_b(q2) R_c(q3).
//  - Space-fixed a-b-c with angles (q1, q2, q3): rotate q1 about the fixed a, then q2 about the
//    fixed b, then q3 about the fixed c: R = R_c(q3) R_b(q2) R_a(q1). Hence space-fixed a-b-c with
//    (q1, q2, q3) equals body-fixed c-b-a with (q3, q2, q1).
//  - Angular velocity w = w_AB and angular acceleration alpha = d/dt w (the same in A and B) of B
//    in A, both in A components, rad/s and rad/s^2. Positive angles rotate right-handedly.
//  - From the DCM (Outten eq. 2.2.3): skew(w) = Rdot R^T, skew(alpha) = Rddot R^T + Rdot Rdot^T.
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace jointload::kane {

enum class RotationSequence {
  BodyXYZ,
  BodyXZY,
  BodyYXZ,
  BodyYZX,
  BodyZXY,
  BodyZYX,  // Tait-Bryan, body-fixed
  BodyXYX,
  BodyXZX,
  BodyYXY,
  BodyYZY,
  BodyZXZ,
  BodyZYZ,  // proper Euler, body-fixed
  SpaceXYZ,
  SpaceXZY,
  SpaceYXZ,
  SpaceYZX,
  SpaceZXY,
  SpaceZYX,
  SpaceXYX,
  SpaceXZX,
  SpaceYXY,
  SpaceYZY,
  SpaceZXZ,
  SpaceZYZ,
};

inline constexpr std::array<RotationSequence, 24> kAllRotationSequences = {
    RotationSequence::BodyXYZ,  RotationSequence::BodyXZY,  RotationSequence::BodyYXZ,
    RotationSequence::BodyYZX,  RotationSequence::BodyZXY,  RotationSequence::BodyZYX,
    RotationSequence::BodyXYX,  RotationSequence::BodyXZX,  RotationSequence::BodyYXY,
    RotationSequence::BodyYZY,  RotationSequence::BodyZXZ,  RotationSequence::BodyZYZ,
    RotationSequence::SpaceXYZ, RotationSequence::SpaceXZY, RotationSequence::SpaceYXZ,
    RotationSequence::SpaceYZX, RotationSequence::SpaceZXY, RotationSequence::SpaceZYX,
    RotationSequence::SpaceXYX, RotationSequence::SpaceXZX, RotationSequence::SpaceYXY,
    RotationSequence::SpaceYZY, RotationSequence::SpaceZXZ, RotationSequence::SpaceZYZ,
};

// True for the Body* sequences.
bool is_body_fixed(RotationSequence sequence);
// The three axes (0, 1, 2 for X, Y, Z) in the order the angles are applied.
std::array<int, 3> sequence_axes(RotationSequence sequence);
// Space-fixed a-b-c <-> body-fixed c-b-a (the same matrix with the angles reversed).
RotationSequence equivalent_reversed(RotationSequence sequence);
// "BodyZYX", "SpaceXYZ", ...
const char* to_string(RotationSequence sequence);

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// skew(v) * u == v x u.
template <typename T>
Mat3<T> skew(const Vec3<T>& v) {
  Mat3<T> m;
  m << T(0), -v(2), v(1), v(2), T(0), -v(0), -v(1), v(0), T(0);
  return m;
}

// Inverse of skew for the skew-symmetric part of m: vee(skew(v)) == v.
template <typename T>
Vec3<T> vee(const Mat3<T>& m) {
  return Vec3<T>(T(0.5) * (m(2, 1) - m(1, 2)), T(0.5) * (m(0, 2) - m(2, 0)),
                 T(0.5) * (m(1, 0) - m(0, 1)));
}

// R_AB of a simple rotation by `angle` about fixed axis `axis` (0, 1, 2).
template <typename T>
Mat3<T> axis_rotation(int axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle);
  const T s = sin(angle);
  Mat3<T> r = Mat3<T>::Identity();
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  r(i, i) = c;
  r(i, j) = -s;
  r(j, i) = s;
  r(j, j) = c;
  return r;
}

namespace detail {
// The sequence as a product R = M0 M1 M2 of simple rotations: factor f rotates about axis[f] by
// the angle with index angle_index[f].
struct RotationFactors {
  std::array<int, 3> axis;
  std::array<int, 3> angle_index;
};
RotationFactors rotation_factors(RotationSequence sequence);
}  // namespace detail

// R_AB for the sequence and angles (q1, q2, q3) [rad].
template <typename T>
Mat3<T> rotation_matrix(RotationSequence sequence, const Vec3<T>& angles) {
  const detail::RotationFactors f = detail::rotation_factors(sequence);
  return axis_rotation(f.axis[0], angles(f.angle_index[0])) *
         axis_rotation(f.axis[1], angles(f.angle_index[1])) *
         axis_rotation(f.axis[2], angles(f.angle_index[2]));
}

// R_AB with w_AB and alpha_AB (both in A components) of a sequence, from the angles, rates and
// second derivatives [rad, rad/s, rad/s^2], each simple rotation evaluated once. With u_f the
// axis of factor f in A: w = sum s_f u_f and
// alpha = sum a_f u_f + (s_0 u_0) x (s_1 u_1) + (s_0 u_0 + s_1 u_1) x (s_2 u_2).
template <typename T>
struct RotationMotion {
  Mat3<T> rotation;
  Vec3<T> angular_velocity;
  Vec3<T> angular_acceleration;
};

template <typename T>
RotationMotion<T> rotation_motion(RotationSequence sequence, const Vec3<T>& angles,
                                  const Vec3<T>& rates, const Vec3<T>& accelerations) {
  const detail::RotationFactors f = detail::rotation_factors(sequence);
  const Mat3<T> m0 = axis_rotation(f.axis[0], angles(f.angle_index[0]));
  const Mat3<T> m01 = m0 * axis_rotation(f.axis[1], angles(f.angle_index[1]));
  const Vec3<T> u0 = Vec3<T>::Unit(f.axis[0]);
  const Vec3<T> u1 = m0.col(f.axis[1]);
  const Vec3<T> u2 = m01.col(f.axis[2]);
  const Vec3<T> w0 = rates(f.angle_index[0]) * u0;
  const Vec3<T> w1 = rates(f.angle_index[1]) * u1;
  const Vec3<T> w2 = rates(f.angle_index[2]) * u2;
  const Vec3<T> w01 = w0 + w1;
  RotationMotion<T> out;
  out.rotation = m01 * axis_rotation(f.axis[2], angles(f.angle_index[2]));
  out.angular_velocity = w01 + w2;
  out.angular_acceleration = accelerations(f.angle_index[0]) * u0 +
                             accelerations(f.angle_index[1]) * u1 +
                             accelerations(f.angle_index[2]) * u2 + w0.cross(w1) + w01.cross(w2);
  return out;
}

// w_AB (returned) and alpha_AB (out) of rotation_motion.
template <typename T>
Vec3<T> angular_velocity_and_acceleration(RotationSequence sequence, const Vec3<T>& angles,
                                          const Vec3<T>& rates, const Vec3<T>& accelerations,
                                          Vec3<T>& angular_acceleration_out) {
  const RotationMotion<T> m = rotation_motion(sequence, angles, rates, accelerations);
  angular_acceleration_out = m.angular_acceleration;
  return m.angular_velocity;
}

// w_AB in A components from angles and angle rates [rad/s].
template <typename T>
Vec3<T> angular_velocity(RotationSequence sequence, const Vec3<T>& angles, const Vec3<T>& rates) {
  const Vec3<T> zero = Vec3<T>::Zero();
  Vec3<T> alpha_unused;
  return angular_velocity_and_acceleration(sequence, angles, rates, zero, alpha_unused);
}

template <typename T>
Vec3<T> angular_acceleration(RotationSequence sequence, const Vec3<T>& angles, const Vec3<T>& rates,
                             const Vec3<T>& accelerations) {
  Vec3<T> alpha;
  angular_velocity_and_acceleration(sequence, angles, rates, accelerations, alpha);
  return alpha;
}

// w_AB in A components from R_AB and its time derivative (eq. 2.2.3: skew(w) = Rdot R^T).
template <typename T>
Vec3<T> angular_velocity_from_dcm(const Mat3<T>& r, const Mat3<T>& r_dot) {
  return vee<T>(r_dot * r.transpose());
}

// alpha_AB in A components from R_AB and its first two time derivatives
// (skew(alpha) = d/dt(Rdot R^T) = Rddot R^T + Rdot Rdot^T).
template <typename T>
Vec3<T> angular_acceleration_from_dcm(const Mat3<T>& r, const Mat3<T>& r_dot,
                                      const Mat3<T>& r_ddot) {
  return vee<T>(r_ddot * r.transpose() + r_dot * r_dot.transpose());
}

}  // namespace jointload::kane
