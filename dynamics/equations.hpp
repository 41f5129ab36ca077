#pragma once
// Kane's equations of a dynamics::ForwardModel (conventions: dynamics/forward_model.hpp),
// templated on the scalar so that ceres::Jet gives the exact Jacobians Newton needs.
//
//   kane_residual:   R(q, qd, qdd, lambda, t) = (M qdd - f - G^T lambda ; Phi(q))
//                    = -(F_r + F*_r ; -Phi)
//   body_kinematics: every body's p, v, a of G and R, w, alpha (N components) from (q, qd, qdd)
// The partial velocities v_r(G), w_r(B) are the velocities of the motion qd = e_r (u = qdot, the
// velocity is linear in qd with no remainder: the joints are scleronomic), so they come out of
// the same recursion, exact, with no symbolic derivation.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "dynamics/forward_model.hpp"

namespace jointload::dynamics {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
struct BodyKinematics {
  Vec3<T> position, velocity, acceleration;  // of G
  Mat3<T> rotation;                          // R_NB
  Vec3<T> angular_velocity, angular_acceleration;
};

template <typename T>
using Kinematics = std::array<BodyKinematics<T>, kMaxBodies>;

namespace detail {

template <typename T>
Mat3<T> axis_angle(const Vector3& k, const T& angle) {
  Mat3<T> skew;
  skew << T(0), T(-k.z()), T(k.y()), T(k.z()), T(0), T(-k.x()), T(-k.y()), T(k.x()), T(0);
  using std::cos;
  using std::sin;
  return Mat3<T>::Identity() + sin(angle) * skew + (T(1) - cos(angle)) * (skew * skew);
}

// The joint's relative motion in J: rotation R_JB, w and alpha of B in J, translation d and its
// first two derivatives in J (all J components).
template <typename T>
struct JointMotion {
  Mat3<T> rotation = Mat3<T>::Identity();
  Vec3<T> w = Vec3<T>::Zero(), alpha = Vec3<T>::Zero();
  Vec3<T> d = Vec3<T>::Zero(), d_dot = Vec3<T>::Zero(), d_ddot = Vec3<T>::Zero();
};

template <typename T, class Q, class QD, class QDD>
JointMotion<T> joint_motion(const Joint& joint, const Q& q, const QD& qd, const QDD& qdd) {
  JointMotion<T> m;
  const int i = joint.first_coordinate;
  switch (joint.kind) {
    case JointKind::Revolute:
      m.rotation = axis_angle<T>(joint.axis, q[i]);
      m.w = joint.axis.cast<T>() * qd[i];
      m.alpha = joint.axis.cast<T>() * qdd[i];
      break;
    case JointKind::Prismatic:
      m.d = joint.axis.cast<T>() * q[i];
      m.d_dot = joint.axis.cast<T>() * qd[i];
      m.d_ddot = joint.axis.cast<T>() * qdd[i];
      break;
    case JointKind::Free:
      for (int k = 0; k < 3; ++k) {
        m.d[k] = q[i + k];
        m.d_dot[k] = qd[i + k];
        m.d_ddot[k] = qdd[i + k];
      }
      [[fallthrough]];
    case JointKind::Spherical: {
      const int a = joint.kind == JointKind::Free ? i + 3 : i;
      const Vec3<T> angles(q[a], q[a + 1], q[a + 2]);
      const Vec3<T> rates(qd[a], qd[a + 1], qd[a + 2]);
      const Vec3<T> accelerations(qdd[a], qdd[a + 1], qdd[a + 2]);
      const kane::RotationMotion<T> r =
          kane::rotation_motion(joint.sequence, angles, rates, accelerations);
      m.rotation = r.rotation;
      m.w = r.angular_velocity;
      m.alpha = r.angular_acceleration;
      break;
    }
  }
  return m;
}

}  // namespace detail

// Kinematics of every body from (q, qd, qdd) (any Eigen vectors of scalar T, model's size).
template <typename T, class Q, class QD, class QDD>
void body_kinematics(const ForwardModel& model, const Q& q, const QD& qd, const QDD& qdd,
                     Kinematics<T>& out) {
  for (const Joint& joint : model.joints()) {
    Mat3<T> r_p = Mat3<T>::Identity();
    Vec3<T> p_p = Vec3<T>::Zero(), v_p = Vec3<T>::Zero(), a_p = Vec3<T>::Zero();
    Vec3<T> w_p = Vec3<T>::Zero(), alpha_p = Vec3<T>::Zero();
    if (joint.parent != kGround) {
      const BodyKinematics<T>& parent = out[joint.parent.index];
      r_p = parent.rotation;
      p_p = parent.position;
      v_p = parent.velocity;
      a_p = parent.acceleration;
      w_p = parent.angular_velocity;
      alpha_p = parent.angular_acceleration;
    }
    const detail::JointMotion<T> m = detail::joint_motion<T>(joint, q, qd, qdd);
    const Mat3<T> r_nj = r_p * joint.parent_orientation.cast<T>();
    // Joint point D = J's origin + d, d fixed in J except for its own rate.
    const Vec3<T> r_od = r_p * joint.parent_offset.cast<T>() + r_nj * m.d;
    const Vec3<T> d_rate = r_nj * m.d_dot;
    const Vec3<T> p_d = p_p + r_od;
    const Vec3<T> v_d = v_p + w_p.cross(r_od) + d_rate;
    const Vec3<T> a_d = a_p + alpha_p.cross(r_od) + w_p.cross(w_p.cross(r_od)) +
                        T(2) * w_p.cross(d_rate) + r_nj * m.d_ddot;
    BodyKinematics<T>& b = out[joint.child.index];
    b.rotation = r_nj * m.rotation;
    const Vec3<T> w_rel = r_nj * m.w;
    b.angular_velocity = w_p + w_rel;
    b.angular_acceleration = alpha_p + r_nj * m.alpha + w_p.cross(w_rel);
    const Vec3<T> c = b.rotation * joint.child_offset.cast<T>();  // G to D, fixed in B
    b.position = p_d - c;
    b.velocity = v_d - b.angular_velocity.cross(c);
    b.acceleration = a_d - b.angular_acceleration.cross(c) -
                     b.angular_velocity.cross(b.angular_velocity.cross(c));
  }
}

// The partial velocities v_r(G), w_r(B) (N components) are the velocities of the motion
// qd = e_r (see kane_residual). JointRates holds, per joint, what they are built from at one q:
// the joint frame's orientation r_nj, the arm r_od from the parent's mass centre to the joint point
// and c from the child's mass centre to it (N components), and, per joint coordinate, the
// relative angular velocity and joint-point velocity of a unit rate (N components).
template <typename T>
struct JointRates {
  Vec3<T> arm_parent = Vec3<T>::Zero(), arm_child = Vec3<T>::Zero();
  std::array<Vec3<T>, 6> angular, linear;
  int first = 0, count = 0;
};

template <typename T, class Q>
void joint_rates(const ForwardModel& model, const Q& q, const Kinematics<T>& k,
                 std::array<JointRates<T>, kMaxBodies>& out) {
  int index = 0;
  for (const Joint& joint : model.joints()) {
    JointRates<T>& j = out[index++];
    const Mat3<T> r_p =
        joint.parent == kGround ? Mat3<T>::Identity() : k[joint.parent.index].rotation;
    const Mat3<T> r_nj = r_p * joint.parent_orientation.cast<T>();
    const int i = joint.first_coordinate;
    j.first = i;
    j.count = dynamics::coordinate_count(joint.kind);
    Vec3<T> d = Vec3<T>::Zero();
    for (int c = 0; c < j.count; ++c) j.angular[c] = j.linear[c] = Vec3<T>::Zero();
    switch (joint.kind) {
      case JointKind::Revolute:
        j.angular[0] = r_nj * joint.axis.cast<T>();
        break;
      case JointKind::Prismatic:
        d = joint.axis.cast<T>() * q[i];
        j.linear[0] = r_nj * joint.axis.cast<T>();
        break;
      case JointKind::Free:
        for (int c = 0; c < 3; ++c) {
          d[c] = q[i + c];
          j.linear[c] = r_nj.col(c);
        }
        [[fallthrough]];
      case JointKind::Spherical: {
        const int a = joint.kind == JointKind::Free ? 3 : 0;
        const kane::detail::RotationFactors f = kane::detail::rotation_factors(joint.sequence);
        const Mat3<T> m0 = kane::axis_rotation(f.axis[0], T(q[i + a + f.angle_index[0]]));
        const Mat3<T> m01 = m0 * kane::axis_rotation(f.axis[1], T(q[i + a + f.angle_index[1]]));
        j.angular[a + f.angle_index[0]] = r_nj.col(f.axis[0]);
        j.angular[a + f.angle_index[1]] = r_nj * m0.col(f.axis[1]);
        j.angular[a + f.angle_index[2]] = r_nj * m01.col(f.axis[2]);
        break;
      }
    }
    j.arm_parent = r_p * joint.parent_offset.cast<T>() + r_nj * d;
    j.arm_child = k[joint.child.index].rotation * joint.child_offset.cast<T>();
  }
}

// Position (N) of a model point.
template <typename T>
Vec3<T> point_position(const ForwardModel& model, const Kinematics<T>& k, PointId id) {
  const ForwardPoint& p = model.point(id);
  if (p.body == kGround) return p.position.cast<T>();
  const BodyKinematics<T>& b = k[p.body.index];
  return b.position + b.rotation * p.position.cast<T>();
}
template <typename T>
Vec3<T> point_velocity(const ForwardModel& model, const Kinematics<T>& k, PointId id) {
  const ForwardPoint& p = model.point(id);
  if (p.body == kGround) return Vec3<T>::Zero();
  const BodyKinematics<T>& b = k[p.body.index];
  return b.velocity + b.angular_velocity.cross(b.rotation * p.position.cast<T>());
}

// Phi of one point constraint and its unit direction n (the multiplier's force direction).
template <typename T>
T constraint_value(const ForwardModel& model, const Kinematics<T>& k, const Constraint& c,
                   Vec3<T>& direction) {
  const Vec3<T> p = point_position(model, k, c.point);
  if (c.kind == ConstraintKind::PointOnPlane) {
    direction = c.normal.cast<T>();
    return direction.dot(p - c.centre.cast<T>());
  }
  const Vec3<T> r = p - c.centre.cast<T>();
  const T length = r.norm();
  direction = r / length;
  return length - T(c.radius);
}

// A height patch at (u, v): the point, outward unit normal and the two tangents dS/du, dS/dv,
// all in N components.
template <typename T>
struct PatchPoint {
  Vec3<T> point, normal, tangent_u, tangent_v;
};
template <typename T>
PatchPoint<T> patch_point(const HeightPatch& patch, const Kinematics<T>& k, const T& u,
                          const T& v) {
  const forces::PolynomialSurface& s = patch.polynomial;
  T f, fu, fv;
  if (patch.sphere_cap) {
    using std::sqrt;
    const T du = u - patch.cap_centre[s.u_axis], dv = v - patch.cap_centre[s.v_axis];
    const T root = sqrt(patch.cap_radius * patch.cap_radius - du * du - dv * dv);
    const double side = s.outward > 0 ? 1.0 : -1.0;  // upper (+) or lower (-) cap
    f = patch.cap_centre[s.height_axis] + side * root;
    fu = -side * du / root;
    fv = -side * dv / root;
  } else {
    const forces::HeightValue<T> h = forces::evaluate(s, u, v);
    f = h.f;
    fu = h.fu;
    fv = h.fv;
  }
  Vec3<T> p, tu = Vec3<T>::Zero(), tv = Vec3<T>::Zero(), n;
  p[s.u_axis] = u;
  p[s.v_axis] = v;
  p[s.height_axis] = f;
  tu[s.u_axis] = T(1);
  tu[s.height_axis] = fu;
  tv[s.v_axis] = T(1);
  tv[s.height_axis] = fv;
  n[s.u_axis] = -fu;
  n[s.v_axis] = -fv;
  n[s.height_axis] = T(1);
  n *= T(s.outward) / n.norm();
  PatchPoint<T> out;
  if (patch.body == kGround) {
    out = {p, n, tu, tv};
  } else {
    const BodyKinematics<T>& b = k[patch.body.index];
    out = {b.position + b.rotation * p, b.rotation * n, b.rotation * tu, b.rotation * tv};
  }
  return out;
}

// The contact of a SurfaceContact at the algebraic unknowns x (lambda, u_a, v_a, u_b, v_b follow
// first_algebraic).
template <typename T, class L>
void surface_contact(const Constraint& c, const Kinematics<T>& k, const L& x, PatchPoint<T>& on_a,
                     PatchPoint<T>& on_b) {
  const int i = c.first_algebraic;
  on_a = patch_point<T>(c.surface_a, k, T(x[i + 1]), T(x[i + 2]));
  on_b = patch_point<T>(c.surface_b, k, T(x[i + 3]), T(x[i + 4]));
}

namespace detail {

template <typename T>
struct JetSize {
  static constexpr int value = 0;  // double
};
template <int K>
struct JetSize<ceres::Jet<double, K>> {
  static constexpr int value = K;
};

// The force elements' loads added to `force`, `moment`: the values from the elements' own
// evaluation, and (T a Jet) their derivatives chained from the element Jacobian and the Jet
// derivatives of the body states (force_element.hpp: dp, dtheta, dv, dw per body).
template <typename T>
void add_element_loads(const ForwardModel& model, const Kinematics<T>& k, double t,
                       std::array<Vec3<T>, kMaxBodies>& force,
                       std::array<Vec3<T>, kMaxBodies>& moment) {
  constexpr int K = JetSize<T>::value;
  static_assert(std::is_same_v<T, double> || K > 0, "double or ceres::Jet<double, K> only");
  for (const auto& element : model.force_elements()) {
    const int nb = element->body_count();
    std::array<ElementBodyState, kMaxElementBodies> states{};
    for (int i = 0; i < nb; ++i) {
      const BodyId body = element->bodies()[i];
      if (body == kGround) continue;
      const BodyKinematics<T>& b = k[body.index];
      for (int r = 0; r < 3; ++r) {
        states[i].pose.translation[r] = forces::value_of(b.position[r]);
        states[i].twist.linear[r] = forces::value_of(b.velocity[r]);
        states[i].twist.angular[r] = forces::value_of(b.angular_velocity[r]);
        for (int c = 0; c < 3; ++c)
          states[i].pose.rotation(r, c) = forces::value_of(b.rotation(r, c));
      }
    }
    ElementLoads loads;
    if constexpr (K == 0) {
      element->evaluate(t, states, loads, nullptr);
      for (int i = 0; i < nb; ++i) {
        const BodyId body = element->bodies()[i];
        if (body == kGround) continue;
        force[body.index] += loads.force[i];
        moment[body.index] += loads.moment[i];
      }
    } else {
      ElementJacobian jacobian;
      element->evaluate(t, states, loads, &jacobian);
      if (loads.inactive) continue;  // zero loads, zero Jacobian (force_element.hpp)
      Eigen::Matrix<double, Eigen::Dynamic, K, 0, kElementStateSize * kMaxElementBodies, K> d(
          kElementStateSize * nb, K);
      d.setZero();
      for (int i = 0; i < nb; ++i) {
        const BodyId body = element->bodies()[i];
        if (body == kGround) continue;
        const BodyKinematics<T>& b = k[body.index];
        const int row = kElementStateSize * i;
        const Mat3<double> r0 = states[i].pose.rotation;
        for (int c = 0; c < K; ++c) {
          Mat3<double> dr;
          for (int x = 0; x < 3; ++x)
            for (int y = 0; y < 3; ++y) dr(x, y) = b.rotation(x, y).v[c];
          const Mat3<double> w = dr * r0.transpose();  // skew for a rotation's derivative
          d(row + 3, c) = 0.5 * (w(2, 1) - w(1, 2));
          d(row + 4, c) = 0.5 * (w(0, 2) - w(2, 0));
          d(row + 5, c) = 0.5 * (w(1, 0) - w(0, 1));
        }
        for (int x = 0; x < 3; ++x) {
          d.row(row + x) = b.position[x].v.transpose();
          d.row(row + 6 + x) = b.velocity[x].v.transpose();
          d.row(row + 9 + x) = b.angular_velocity[x].v.transpose();
        }
      }
      Eigen::Matrix<double, Eigen::Dynamic, K, 0, 6 * kMaxElementBodies, K> dl(6 * nb, K);
      dl.noalias() = jacobian.lazyProduct(d);  // small: no blocked general product
      for (int i = 0; i < nb; ++i) {
        const BodyId body = element->bodies()[i];
        if (body == kGround) continue;
        for (int x = 0; x < 3; ++x) {
          force[body.index][x] += T(loads.force[i][x], dl.row(6 * i + x).transpose());
          moment[body.index][x] += T(loads.moment[i][x], dl.row(6 * i + 3 + x).transpose());
        }
      }
    }
  }
}

}  // namespace detail

// The body loads of applied_loads: everything but the constraint forces (gravity, springs,
// ligaments, known loads, force elements), written into force, moment (functions of the body
// states only, so kane_residual_mixed can form them with a smaller Jet).
template <typename T>
void body_loads(const ForwardModel& model, const Kinematics<T>& k, double t,
                std::array<Vec3<T>, kMaxBodies>& force, std::array<Vec3<T>, kMaxBodies>& moment) {
  const int nb = model.body_count();
  for (int b = 0; b < nb; ++b) {
    force[b] = model.bodies()[b].mass * model.gravity().cast<T>();
    moment[b].setZero();
  }
  const auto add_force_at = [&](BodyId body, const Vec3<T>& at, const Vec3<T>& f) {
    if (body == kGround) return;
    force[body.index] += f;
    moment[body.index] += (at - k[body.index].position).cross(f);
  };
  const auto add_force = [&](PointId at, const Vec3<T>& f) {
    add_force_at(model.point(at).body, point_position(model, k, at), f);
  };
  // A straight element between two points pulling them together with tension(length, rate).
  // A tension-only element no longer than `slack_below` carries nothing there (its law gives
  // exactly zero, derivatives included): skipped before its rate and forces are formed.
  const auto add_tension = [&](PointId a, PointId b, double slack_below, const auto& tension_of) {
    const Vec3<T> pa = point_position(model, k, a), pb = point_position(model, k, b);
    const Vec3<T> d = pb - pa;
    const T length = d.norm();
    if (!(forces::value_of(length) > slack_below)) return;
    const Vec3<T> e = d / length;
    const T rate = e.dot(point_velocity(model, k, b) - point_velocity(model, k, a));
    const T tension = tension_of(length, rate);
    add_force_at(model.point(a).body, pa, tension * e);
    add_force_at(model.point(b).body, pb, -tension * e);
  };
  constexpr double kNeverSlack = -std::numeric_limits<double>::infinity();
  for (const PointSpring& s : model.springs())
    add_tension(s.a, s.b,
                s.law.mode == forces::SpringMode::kTensionOnly ? s.law.free_length_m : kNeverSlack,
                [&](const T& length, const T& rate) {
                  return forces::spring_tension(s.law, length, rate).tension;
                });
  for (const PointLigament& s : model.ligaments())  // slack while strain <= 0 (L <= L0)
    add_tension(s.a, s.b, s.law.reference_length_m, [&](const T& length, const T& rate) {
      return forces::ligament_tension(s.law, length, rate).tension;
    });
  for (const KnownLoad& l : model.known_loads()) {
    Vec3<T> value = l.value(t).template cast<T>();
    if (l.in_body_axes) {
      const BodyId on = l.is_torque ? l.body : model.point(l.point).body;
      if (on != kGround) value = k[on.index].rotation * value;
    }
    if (l.is_torque) {
      if (l.body != kGround) moment[l.body.index] += value;
    } else {
      add_force(l.point, value);
    }
  }
  detail::add_element_loads<T>(model, k, t, force, moment);
}

// The constraint forces lambda n of the point constraints and closed surface contacts, added to
// force, moment. `contact_points` (optional): every SurfaceContact's (on_a, on_b) at lambda, two
// per contact in constraint order, as surface_contact gives them; nullptr: evaluated here.
template <typename T, class L>
void add_constraint_loads(const ForwardModel& model, const Kinematics<T>& k, const L& lambda,
                          std::array<Vec3<T>, kMaxBodies>& force,
                          std::array<Vec3<T>, kMaxBodies>& moment,
                          const PatchPoint<T>* contact_points = nullptr) {
  const auto add_force_at = [&](BodyId body, const Vec3<T>& at, const Vec3<T>& f) {
    if (body == kGround) return;
    force[body.index] += f;
    moment[body.index] += (at - k[body.index].position).cross(f);
  };
  int contact = 0;
  for (const Constraint& c : model.constraints()) {
    const bool surface = c.kind == ConstraintKind::SurfaceContact;
    const int this_contact = surface ? contact++ : -1;
    if (c.released) continue;                                 // no force; its unknown is the gap
    if (c.kind == ConstraintKind::CoordinateDrive) continue;  // a generalized force: kane_residual
    const T magnitude = T(lambda[c.first_algebraic]);
    if (surface) {
      PatchPoint<T> a, b;
      if (contact_points) {
        a = contact_points[2 * this_contact];
        b = contact_points[2 * this_contact + 1];
      } else {
        surface_contact(c, k, lambda, a, b);
      }
      const Vec3<T> f = magnitude * a.normal;
      add_force_at(c.surface_b.body, b.point, f);
      add_force_at(c.surface_a.body, b.point, -f);
    } else {
      Vec3<T> n;
      constraint_value(model, k, c, n);
      add_force_at(model.point(c.point).body, point_position(model, k, c.point), magnitude * n);
    }
  }
}

// Resultant applied force and moment about G on every body: body_loads plus the constraint forces
// lambda n (multipliers in the model's constraint order; a drive's multiplier is a generalized
// force, added by kane_residual). `contact_points` as add_constraint_loads.
template <typename T, class L>
void applied_loads(const ForwardModel& model, const Kinematics<T>& k, const L& lambda, double t,
                   std::array<Vec3<T>, kMaxBodies>& force, std::array<Vec3<T>, kMaxBodies>& moment,
                   const PatchPoint<T>* contact_points = nullptr) {
  body_loads<T>(model, k, t, force, moment);
  add_constraint_loads<T>(model, k, lambda, force, moment, contact_points);
}

// Generalized active plus inertia forces -(F_r + F*_r) of the resultant loads (force at G and
// moment about G of every body, N components) into r[0..n): r_s = -sum_B v_s(G).F_B + w_s(B).M_B
// with the partial velocities of joint_rates. The motion qd = e_s moves only the subtree of the
// joint owning s, rigidly about that joint's point D: v_s(G) = l_s + a_s x (G - D), w_s = a_s (l_s,
// a_s the joint's unit-rate velocities), so r_s = -(l_s.F_sub + a_s.M_sub,D) with the subtree's
// resultant, accumulated child to parent in one backward pass over the joints (O(n), rather than
// one velocity recursion per coordinate). `force` and `moment` are used up as the accumulators.
template <typename T, class R>
void generalized_forces(const ForwardModel& model, const Kinematics<T>& k,
                        const std::array<JointRates<T>, kMaxBodies>& rates,
                        std::array<Vec3<T>, kMaxBodies>& force,
                        std::array<Vec3<T>, kMaxBodies>& moment, R& r) {
  const std::vector<Joint>& joints = model.joints();
  for (int index = static_cast<int>(joints.size()) - 1; index >= 0; --index) {
    const Joint& joint = joints[index];
    const JointRates<T>& j = rates[index];
    const int b = joint.child.index;
    // Subtree resultant about D = G + arm_child.
    const Vec3<T> moment_d = moment[b] - j.arm_child.cross(force[b]);
    for (int c = 0; c < j.count; ++c)
      r[j.first + c] = -(j.linear[c].dot(force[b]) + j.angular[c].dot(moment_d));
    if (joint.parent == kGround) continue;
    const int p = joint.parent.index;
    force[p] += force[b];
    moment[p] += moment[b] + (k[b].position - k[p].position).cross(force[b]);
  }
}

namespace detail {
// A Jet<KB> (or double) as a Jet<K>, K >= KB: the same value, its derivatives in the first KB
// slots, zero beyond (the identity for the same type).
template <typename T, typename TB>
T promote(const TB& x) {
  if constexpr (std::is_same_v<T, TB>) {
    return x;
  } else if constexpr (std::is_same_v<TB, double>) {
    return T(x);
  } else {
    T out(x.a);
    out.v.template head<JetSize<TB>::value>() = x.v;
    return out;
  }
}
template <typename T, typename TB>
Vec3<T> promote(const Vec3<TB>& x) {
  return Vec3<T>(promote<T>(x[0]), promote<T>(x[1]), promote<T>(x[2]));
}
template <typename T, typename TB>
Mat3<T> promote(const Mat3<TB>& x) {
  Mat3<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = promote<T>(x(i, j));
  return out;
}
}  // namespace detail

// kane_residual with two scalars: TB for everything that depends on (q, qd, qdd) only (the
// kinematics, body loads, inertia, partial velocities), T for what also depends on the
// algebraic unknowns (contact points, constraint forces, constraint rows) and for r. With
// Jets, TB = Jet<n> seeded on q alone and T = Jet<n + m> whose first n slots are TB's: the
// derivative work of the body-only part shrinks by n / (n + m) (forward_system.hpp's Jacobian).
// The values are those of kane_residual<T>. q, qd, qdd: vectors of TB; lambda and r: of T.
template <typename T, typename TB, class V, class L, class R>
void kane_residual_mixed(const ForwardModel& model, const V& q, const V& qd, const V& qdd,
                         const L& lambda, double t, R& r) {
  const int n = model.coordinate_count();
  const int nb = model.body_count();
  Kinematics<TB> kb;
  body_kinematics<TB>(model, q, qd, qdd, kb);
  std::array<Vec3<TB>, kMaxBodies> force_b, moment_b, inertia_force, inertia_moment;
  body_loads<TB>(model, kb, t, force_b, moment_b);
  for (int b = 0; b < nb; ++b) {  // R* = -m a, T* = -(I alpha + w x I w), added after the
    // constraint forces (the order of the sums as applied_loads + inertia: same rounding)
    const ForwardBody& body = model.bodies()[b];
    const Mat3<TB> inertia =
        kb[b].rotation * body.central_inertia.cast<TB>() * kb[b].rotation.transpose();
    const Vec3<TB>& w = kb[b].angular_velocity;
    inertia_force[b] = body.mass * kb[b].acceleration;
    inertia_moment[b] = inertia * kb[b].angular_acceleration + w.cross(inertia * w);
  }
  // Partial velocities: the motion qd = e_r at rest (value part of a Jet is what matters; the
  // derivative of the partial velocity with respect to q comes along when T is a Jet), from the
  // joints' unit-rate velocities (joint_rates), the orientations of this q computed once.
  std::array<JointRates<TB>, kMaxBodies> rates_b;
  joint_rates<TB>(model, q, kb, rates_b);

  // The same in T (no copies when T = TB).
  Kinematics<T> k_promoted;
  std::array<Vec3<T>, kMaxBodies> force, moment;
  std::array<JointRates<T>, kMaxBodies> rates_promoted;
  const Kinematics<T>* kp = nullptr;
  const std::array<JointRates<T>, kMaxBodies>* rates = nullptr;
  if constexpr (std::is_same_v<T, TB>) {
    kp = &kb;
    rates = &rates_b;
    force = force_b;
    moment = moment_b;
  } else {
    for (int b = 0; b < nb; ++b) {
      BodyKinematics<T>& o = k_promoted[b];
      const BodyKinematics<TB>& i = kb[b];
      o.position = detail::promote<T>(i.position);
      o.velocity = detail::promote<T>(i.velocity);
      o.acceleration = detail::promote<T>(i.acceleration);
      o.rotation = detail::promote<T>(i.rotation);
      o.angular_velocity = detail::promote<T>(i.angular_velocity);
      o.angular_acceleration = detail::promote<T>(i.angular_acceleration);
      force[b] = detail::promote<T>(force_b[b]);
      moment[b] = detail::promote<T>(moment_b[b]);
    }
    const int nj = static_cast<int>(model.joints().size());
    for (int j = 0; j < nj; ++j) {
      const JointRates<TB>& i = rates_b[j];
      JointRates<T>& o = rates_promoted[j];
      o.first = i.first;
      o.count = i.count;
      o.arm_parent = detail::promote<T>(i.arm_parent);
      o.arm_child = detail::promote<T>(i.arm_child);
      for (int c = 0; c < i.count; ++c) {
        o.angular[c] = detail::promote<T>(i.angular[c]);
        o.linear[c] = detail::promote<T>(i.linear[c]);
      }
    }
    kp = &k_promoted;
    rates = &rates_promoted;
  }
  const Kinematics<T>& k = *kp;
  // Every surface contact's points, once for its force and its rows.
  constexpr int kKeptContacts = 8;
  std::array<PatchPoint<T>, 2 * kKeptContacts> contact_points;
  int contacts = 0;
  for (const Constraint& c : model.constraints())
    if (c.kind == ConstraintKind::SurfaceContact) {
      if (contacts < kKeptContacts)
        surface_contact(c, k, lambda, contact_points[2 * contacts],
                        contact_points[2 * contacts + 1]);
      ++contacts;
    }
  const bool kept = contacts <= kKeptContacts;
  add_constraint_loads<T>(model, k, lambda, force, moment, kept ? contact_points.data() : nullptr);
  for (int b = 0; b < nb; ++b) {
    force[b] -= detail::promote<T>(inertia_force[b]);
    moment[b] -= detail::promote<T>(inertia_moment[b]);
  }
  generalized_forces<T>(model, k, *rates, force, moment, r);
  for (const CoordinateSpring& s : model.coordinate_springs())
    r[s.coordinate] += detail::promote<T>(
        TB(s.stiffness * (q[s.coordinate] - s.rest) + s.damping * qd[s.coordinate]));
  int contact = 0;
  for (const Constraint& c : model.constraints()) {
    const int row = n + c.first_algebraic;
    if (c.kind == ConstraintKind::SurfaceContact) {
      PatchPoint<T> a, b;
      if (kept) {
        a = contact_points[2 * contact];
        b = contact_points[2 * contact + 1];
      } else {
        surface_contact(c, k, lambda, a, b);
      }
      ++contact;
      Vec3<T> gap = a.point - b.point;
      if (c.released) gap += T(lambda[c.first_algebraic]) * a.normal;  // B = A + g n_A
      for (int i = 0; i < 3; ++i) r[row + i] = gap[i];
      r[row + 3] = a.normal.dot(b.tangent_u);
      r[row + 4] = a.normal.dot(b.tangent_v);
    } else if (c.kind == ConstraintKind::CoordinateDrive) {
      r[row] = detail::promote<T>(TB(q[c.coordinate] - c.drive(t)[0]));
      r[c.coordinate] -= T(lambda[c.first_algebraic]);
    } else {
      Vec3<T> unused;
      r[row] = constraint_value(model, k, c, unused);
    }
  }
}

// R = (M qdd - f - G^T lambda ; Phi): n + algebraic_count rows into r (Eigen vector of T);
// `lambda` holds all algebraic unknowns (multipliers and contact coordinates).
template <typename T, class V, class L, class R>
void kane_residual(const ForwardModel& model, const V& q, const V& qd, const V& qdd,
                   const L& lambda, double t, R& r) {
  kane_residual_mixed<T, T>(model, q, qd, qdd, lambda, t, r);
}

}  // namespace jointload::dynamics
