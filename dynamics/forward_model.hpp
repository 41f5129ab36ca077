#pragma once
// dynamics::ForwardModel — a rigid multibody system whose motion is a function of generalized
// coordinates q, for forward dynamics by Kane's method (kane/kane.hpp gives the method and the
// notation; this file adds the kinematic map and the constraints).
//
// Kinematic map. Bodies form a tree of joints, each joint declared after its parent's: joint j
// connects parent P (ground or an earlier body) to child B. With the joint frame J fixed in P at
// `parent_offset` (from P's mass centre, P axes; ground: from N's origin) and turned by the
// constant `parent_orientation` (J components -> P components), the joint's coordinates give
//   Revolute (1 q):   R_JB = rotation about `axis` (J components) by q [rad], no translation
//   Prismatic (1 q):  R_JB = I, translation q `axis` [m]
//   Spherical (3 q):  R_JB = kane::rotation_matrix(sequence, q) (Euler angles: singular where the
//                     sequence is, e.g. theta = 0 for z-x-z; pick a sequence away from the motion)
//   Free (6 q):       translation (q1, q2, q3) in J components [m], then R_JB from (q4, q5, q6)
// and the child's pose R_NB = R_NP R_PJ R_JB, p_G = p_J + R_NJ d - R_NB c, where d is the
// translation and c = `child_offset` the joint point from B's mass centre in B axes.
//
// Generalized speeds: u = qdot (so the partial velocity of point Q is v_r(Q) = d p_Q / d q_r).
// Kane's equations F_r + F*_r = 0 for these real speeds read M(q) qdd = f(q, qd, t) + G(q)^T
// lambda:
//   M_rs = sum_B m v_r(G).v_s(G) + w_r(B).I w_s(B),
//   f_r  = sum_B v_r(G).(F_B - m a_G,bias) + w_r(B).(T_B - I alpha_bias - w x I w),
// "bias" = the acceleration with qdd = 0; F_B, T_B the applied loads (gravity at G, springs,
// ligament bundles, known forces and torques in N or body axes, coordinate spring-dampers); G the
// constraint directions below.
//
// Holonomic constraints (rows of Phi(q) = 0), each with a multiplier lambda that is the magnitude
// of a workless constraint force lambda n at the constrained point (positive along n, on the
// constrained body, equal and opposite on the other one): its generalized force lambda n.v_r(P)
// equals lambda dPhi/dq_r, so G = dPhi/dq and lambda is a force [N] with a meaning.
//   PointOnPlane:  n.(p_P - c) = 0, n the plane normal (ground), c a point of the plane
//   PointOnSphere: |p_P - c| - radius = 0, n = (p_P - c)/|p_P - c|
//   SurfaceContact (Engin & Moeinzadeh 1982, eq. 68-76): height-field surface A on body A (or
//     ground) touches surface B on body B at one point; the contact points' patch coordinates
//     (u_a, v_a, u_b, v_b) are extra algebraic unknowns solved with the motion. Five equations:
//     S_A(u_a, v_a) = S_B(u_b, v_b) (3, N components) and n_A . dS_B/du_b = n_A . dS_B/dv_b = 0
//     (the normals colinear, written as A's normal orthogonal to B's tangents). The force is
//     lambda n_A on B at the contact point (n_A: A's outward normal, so lambda > 0 presses the
//     surfaces together), -lambda n_A on A. Its power lambda n_A . (v_B - v_A)(C) vanishes while
//     the surfaces stay in contact, so it is workless; lambda is the contact force [N].
//   CoordinateDrive: q_c - s(t) = 0, a prescribed (rheonomic) coordinate such as a test machine's
//     ram: G's row is e_c and lambda is the generalized force the drive applies along q_c [N or
//     N m], so the drive's power is lambda qdot_c. `drive` returns (s, sdot, sddot) at t.
// Force elements (force_element.hpp): loads from body poses and velocities (ligaments, deformable
// contact, springs), added to F_B, T_B; their stored energy counts in energy().elastic.
// Algebraic unknowns, in constraint order: point constraints and drives 1 (lambda), surface
// contacts 5 (lambda, u_a, v_a, u_b, v_b); residual rows likewise (Constraint::first_algebraic).
// Frames and units as kane/model.hpp: SI, vectors in N components unless said.
//
// Model-building mistakes throw std::invalid_argument naming the declaration.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/force_element.hpp"

#include "forces/contact_geometry.hpp"
#include "forces/ligament_law.hpp"
#include "forces/spring.hpp"
#include "kane/dimensions.hpp"
#include "kane/model.hpp"
#include "kane/rotation.hpp"

namespace jointload::dynamics {

using kane::BodyId;
using kane::kGround;
using kane::Matrix3;
using kane::PointId;
using kane::Vector3;

inline constexpr int kMaxCoordinates = 24;
inline constexpr int kMaxBodies = 8;  // moving bodies

enum class JointKind { Revolute, Prismatic, Spherical, Free };
int coordinate_count(JointKind kind);

struct Joint {
  std::string name;
  JointKind kind = JointKind::Revolute;
  BodyId parent = kGround;
  BodyId child;
  Vector3 parent_offset = Vector3::Zero();
  Matrix3 parent_orientation = Matrix3::Identity();
  Vector3 child_offset = Vector3::Zero();
  Vector3 axis = Vector3::UnitZ();  // Revolute, Prismatic (unit, J components)
  kane::RotationSequence sequence = kane::RotationSequence::BodyXYZ;  // Spherical, Free
  int first_coordinate = 0;
};

struct ForwardBody {
  std::string name;
  double mass = 0.0;                          // [kg]
  Matrix3 central_inertia = Matrix3::Zero();  // about G, body axes [kg m^2]
  int joint = -1;                             // the joint that moves it
};

struct ForwardPoint {
  std::string name;
  BodyId body = kGround;
  Vector3 position = Vector3::Zero();  // from G in body axes; ground: from N's origin
};

// Linear spring(-damper) between two points (forces/spring.hpp: tension pulls them together).
struct PointSpring {
  std::string name;
  PointId a, b;
  forces::LinearSpring law;
};

// A straight ligament bundle between two points with a forces::LigamentLaw (tension only,
// pulls them together; e.g. Engin's k (L - l)^2 or Outten's k eps^2).
struct PointLigament {
  std::string name;
  PointId a, b;
  forces::LigamentLaw law;
};

// Q_r = -k (q_r - q0) - c qdot_r on one coordinate (a torsional or axial spring-damper).
struct CoordinateSpring {
  std::string name;
  int coordinate = 0;
  double stiffness = 0.0, rest = 0.0, damping = 0.0;
};

// A known force (at a point) or torque (on a body) given as a function of time, N components,
// or, with `in_body_axes`, in the axes of the body it acts on (a follower load that turns with
// the body: the force's or torque's body components are the function of time).
struct KnownLoad {
  std::string name;
  bool is_torque = false;
  bool in_body_axes = false;
  PointId point;  // force
  BodyId body;    // torque
  std::function<Vector3(double)> value;
};

// A height field h = f(u, v) on a body (forces::PolynomialSurface: its axes, outward sign and
// coefficients), or a spherical cap of `cap_radius` about `cap_centre` (body axes) on the side
// given by the surface's `outward`: -1 the lower cap h = c_h - sqrt(r^2 - du^2 - dv^2) of a ball
// (material above it), +1 the upper cap. Used where a closed form is wanted (a ball on a plane
// keeps its centre at height r).
struct HeightPatch {
  BodyId body = kGround;
  forces::PolynomialSurface polynomial;
  bool sphere_cap = false;
  Vector3 cap_centre = Vector3::Zero();
  double cap_radius = 0.0;
};

enum class ConstraintKind { PointOnPlane, PointOnSphere, SurfaceContact, CoordinateDrive };
struct Constraint {
  std::string name;
  ConstraintKind kind = ConstraintKind::PointOnPlane;
  PointId point;                                       // on a moving body
  Vector3 centre = Vector3::Zero();                    // plane point or sphere centre, ground
  Vector3 normal = Vector3::UnitY();                   // plane normal (unit), ground
  double radius = 0.0;                                 // sphere
  HeightPatch surface_a, surface_b;                    // SurfaceContact (point unused)
  int coordinate = 0;                                  // CoordinateDrive (point unused)
  std::function<std::array<double, 3>(double)> drive;  // CoordinateDrive: (s, sdot, sddot)(t)
  // SurfaceContact only: released (a unilateral contact that has lifted off) carries no force,
  // and its multiplier unknown is instead the gap g along A's outward normal between the points
  // with colinear normals: rows S_B(u_b, v_b) = S_A(u_a, v_a) + g n_A and the same two normal
  // rows, so the contact-to-be is tracked and re-contact is g = 0. Set it on a copy of the model
  // (ForwardModel::set_released) between steps.
  bool released = false;
  int first_algebraic = 0;  // set by add_constraint
};
int algebraic_count(ConstraintKind kind);

class ForwardModel {
 public:
  BodyId add_body(std::string name, double mass, const Matrix3& central_inertia);
  PointId add_point(std::string name, BodyId body, const Vector3& position);
  PointId mass_centre(BodyId body) const { return mass_centres_.at(body.index); }
  // One joint per body, parent declared (and jointed) before child. Returns the first coordinate.
  int add_joint(Joint joint);
  void set_gravity(const Vector3& gravity) { gravity_ = gravity; }
  void add_spring(PointSpring spring);
  void add_ligament(PointLigament ligament);
  void add_coordinate_spring(CoordinateSpring spring);
  void add_known_load(KnownLoad load);
  int add_constraint(Constraint constraint);  // returns its first algebraic index (lambda)
  // Releases (true) or closes (false) a SurfaceContact (Constraint::released).
  void set_released(int constraint, bool released);
  void add_force_element(std::shared_ptr<const ForceElement> element);

  int body_count() const { return static_cast<int>(bodies_.size()); }
  int coordinate_count() const { return coordinate_count_; }
  int constraint_count() const { return static_cast<int>(constraints_.size()); }
  int algebraic_count() const { return algebraic_count_; }  // multipliers + contact coordinates
  // lambda (else a patch coordinate, or the gap of a released contact)
  bool is_multiplier(int algebraic) const;
  const ForwardBody& body(BodyId id) const { return bodies_.at(id.index); }
  const ForwardPoint& point(PointId id) const { return points_.at(id.index); }
  const std::vector<ForwardBody>& bodies() const { return bodies_; }
  const std::vector<ForwardPoint>& points() const { return points_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<PointSpring>& springs() const { return springs_; }
  const std::vector<PointLigament>& ligaments() const { return ligaments_; }
  const std::vector<CoordinateSpring>& coordinate_springs() const { return coordinate_springs_; }
  const std::vector<KnownLoad>& known_loads() const { return known_loads_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<std::shared_ptr<const ForceElement>>& force_elements() const {
    return force_elements_;
  }
  const Vector3& gravity() const { return gravity_; }
  // Throws std::invalid_argument unless every body has a joint.
  void check_complete() const;

 private:
  void check_point(PointId id, const std::string& what) const;
  std::vector<ForwardBody> bodies_;
  std::vector<PointId> mass_centres_;
  std::vector<ForwardPoint> points_;
  std::vector<Joint> joints_;
  std::vector<PointSpring> springs_;
  std::vector<PointLigament> ligaments_;
  std::vector<CoordinateSpring> coordinate_springs_;
  std::vector<KnownLoad> known_loads_;
  std::vector<Constraint> constraints_;
  std::vector<std::shared_ptr<const ForceElement>> force_elements_;
  Vector3 gravity_ = Vector3::Zero();
  int coordinate_count_ = 0;
  int algebraic_count_ = 0;
};

}  // namespace jointload::dynamics
