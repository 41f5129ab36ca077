#pragma once
// Models shared by the forward-dynamics tests.
#include <Eigen/Dense>  // inverse()

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_model.hpp"
#include "kane/rotation.hpp"

namespace jointload::dynamics::testing {

struct LinkData {
  double mass;
  Matrix3 inertia;
  double upper, lower;  // pivot above G and tip below G along the link's y [m]
};

inline Matrix3 inertia(double xx, double yy, double zz, double xy, double xz, double yz) {
  Matrix3 i;
  i << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return i;
}

inline LinkData link1() {
  return {1.2, inertia(0.020, 0.005, 0.018, 0.001, -0.0005, 0.0008), 0.25, 0.25};
}
inline LinkData link2() {
  return {0.8, inertia(0.010, 0.003, 0.011, -0.0007, 0.0003, 0.0004), 0.2, 0.2};
}

// 3-D double pendulum: two spherical joints (body-fixed x-y-z angles, Simbody's Gimbal), gravity
// -y.
inline ForwardModel double_pendulum() {
  ForwardModel m;
  const LinkData a = link1(), b = link2();
  const BodyId first = m.add_body("link1", a.mass, a.inertia);
  const BodyId second = m.add_body("link2", b.mass, b.inertia);
  Joint j1;
  j1.name = "shoulder";
  j1.kind = JointKind::Spherical;
  j1.child = first;
  j1.child_offset = Vector3(0, a.upper, 0);
  j1.sequence = kane::RotationSequence::BodyXYZ;
  m.add_joint(j1);
  Joint j2 = j1;
  j2.name = "elbow";
  j2.parent = first;
  j2.child = second;
  j2.parent_offset = Vector3(0, -a.lower, 0);
  j2.child_offset = Vector3(0, b.upper, 0);
  m.add_joint(j2);
  m.set_gravity(Vector3(0, -9.81, 0));
  return m;
}

// Planar-free hinge pair: a revolute about ground z, then one about link1's x (non-parallel axes,
// so the motion is 3-D).
inline ForwardModel hinge_pair() {
  ForwardModel m;
  const LinkData a = link1(), b = link2();
  const BodyId first = m.add_body("link1", a.mass, a.inertia);
  const BodyId second = m.add_body("link2", b.mass, b.inertia);
  Joint j1;
  j1.name = "hinge z";
  j1.child = first;
  j1.child_offset = Vector3(0, a.upper, 0);
  j1.axis = Vector3::UnitZ();
  m.add_joint(j1);
  Joint j2 = j1;
  j2.name = "hinge x";
  j2.parent = first;
  j2.child = second;
  j2.parent_offset = Vector3(0, -a.lower, 0);
  j2.child_offset = Vector3(0, b.upper, 0);
  j2.axis = Vector3::UnitX();
  m.add_joint(j2);
  m.set_gravity(Vector3(0, -9.81, 0));
  return m;
}

inline Eigen::VectorXd pendulum_q0() {
  Eigen::VectorXd q(6);
  q << 0.4, -0.3, 0.2, -0.5, 0.6, 0.1;
  return q;
}
inline Eigen::VectorXd pendulum_qd0() {
  Eigen::VectorXd qd(6);
  qd << 1.0, -0.5, 0.8, 0.3, 1.2, -0.7;
  return qd;
}

// A free body (translation, then body-fixed x-y-z angles) whose point P slides on the ground plane
// y = 0 (bilateral, frictionless), under gravity -y.
inline Vector3 slider_point() { return Vector3(0.05, -0.12, 0.03); }
inline ForwardModel sliding_body(bool sphere) {
  ForwardModel m;
  const LinkData a = link1();
  const BodyId body = m.add_body("block", a.mass, a.inertia);
  Joint j;
  j.name = "free";
  j.kind = JointKind::Free;
  j.child = body;
  j.sequence = kane::RotationSequence::BodyXYZ;
  m.add_joint(j);
  m.set_gravity(Vector3(0, -9.81, 0));
  Constraint c;
  c.name = "P on the floor";
  c.point = m.add_point("P", body, slider_point());
  if (sphere) {
    c.kind = ConstraintKind::PointOnSphere;
    c.centre = Vector3(0, -1.0, 0);
    c.radius = 1.0;
  } else {
    c.kind = ConstraintKind::PointOnPlane;
    c.centre = Vector3::Zero();
    c.normal = Vector3::UnitY();
  }
  m.add_constraint(c);
  return m;
}

// A consistent start of the sliding body: P on the surface, its normal velocity zero.
inline void sliding_start(bool sphere, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const Vector3 angles(0.3, -0.2, 0.5);
  const Matrix3 r = kane::rotation_matrix(kane::RotationSequence::BodyXYZ, angles);
  const Vector3 p_point(0.1, 0.0, -0.05);  // on the plane y = 0 and on the sphere's top region
  Vector3 point_on = p_point;
  Vector3 normal = Vector3::UnitY();
  if (sphere) {  // project onto the sphere of radius 1 about (0, -1, 0)
    const Vector3 centre(0, -1.0, 0);
    normal = (p_point - centre).normalized();
    point_on = centre + normal;
  }
  const Vector3 g = point_on - r * slider_point();
  const Vector3 w(0.8, -1.1, 0.6);
  Vector3 v(0.4, 0.3, -0.2);
  const Vector3 v_point = v + w.cross(r * slider_point());
  v -= normal * normal.dot(v_point);
  // Angle rates from w: columns of w(rates) are the rates' unit contributions.
  Matrix3 e;
  for (int i = 0; i < 3; ++i)
    e.col(i) =
        kane::angular_velocity<double>(kane::RotationSequence::BodyXYZ, angles, Vector3::Unit(i));
  q.resize(6);
  qd.resize(6);
  q << g, angles;
  qd << v, e.inverse() * w;
}

}  // namespace jointload::dynamics::testing
