#pragma once
// Contact geometry between analytic surfaces on two rigid bodies A and B: the contact points,
// normal, penetration depth and its rate, from the bodies' poses and twists (rigid_motion.hpp).
// Triangle meshes are in mesh_contact.hpp.
//
// Surfaces (each given in its own body's frame, SI units):
//  - SphereSurface: centre, radius; kSolid (a ball: capitellum, radial head) or kCavity (a
//    spherical socket: material outside the sphere, e.g. the radial fovea).
//  - PlaneSurface: a point and the outward unit normal; material on the -normal side.
//  - CylinderSurface: infinite; a point on the axis, the axis direction, radius; kSolid or
//    kCavity (a bore).
//  - PolynomialSurface: a height field h = f(u, v) = sum_{p+q<=n} a_pq u^p v^q over a patch
//    (Engin & Moeinzadeh 1982 eq. 1; the surfaces `jointload fit-surface` fits), where h, u, v
//    are three distinct body axes: Engin's y = f(x, z) is height_axis 1, u_axis 0, v_axis 2; his
//    trochlear notch x' = f(y', z') is height_axis 0, u_axis 1, v_axis 2. Coefficients in the
//    order of kinematics_input/surface_fit.hpp and Engin's tables (p major, q minor: a00, a01, ...
//    a0n, a10, ..., an0). `outward` = +1 when the body's material lies at h < f (the outward
//    normal has a positive h component), -1 when it lies at h > f. The fit holds on its patch
//    only: u, v bounds (default unbounded) beyond which no contact is reported.
//
// Conventions of the result (ContactPoint, all in world components):
//  - normal n: unit, the outward normal of B at the contact, so the contact force on A is +F n
//    and on B -F n, both applied at `point` (the midpoint of point_a and point_b; one line of
//    action, no spurious moment).
//  - point_a: the deepest point of A's surface inside B (or, when separated, the point of A
//    closest to B); point_b: its counterpart on B's surface; depth = (point_b - point_a) . n,
//    positive when overlapping, minus the gap when separated. touching = depth > 0.
//  - depth_rate = n . (v_B(point_b) - v_A(point_a)) with the material-point velocities of the two
//    bodies. Exact for these smooth surfaces: point_b - point_a is parallel to n and the sliding of
//    the contact points over the surfaces is tangent, so neither contributes.
//
// Pairs and methods:
//  - sphere-sphere, sphere-plane, sphere-cylinder (solid or cavity, as geometry allows): closed
//    form on the centres.
//  - polynomial vs sphere/plane/cylinder: B's signed distance phi_B (negative inside B) is
//    minimised over A's patch by Newton's method on grad_(u,v) phi_B(S_A(u, v)) = 0, its
//    Jacobian by ceres::Jet<double, 2>; depth = -phi_B at the minimum, n = grad phi_B there, and
//    point_b = point_a - phi_B n (phi_B is an exact distance for these three shapes).
//  - polynomial vs polynomial: the common normal, Newton on the four patch parameters
//    (u_a, v_a, u_b, v_b) with (S_a - S_b) . dS_b/du = (S_a - S_b) . dS_b/dv = 0 (point_a lies on
//    B's normal through point_b) and N_b . dS_a/du = N_b . dS_a/dv = 0 (the normals are
//    parallel); Jacobian by ceres::Jet<double, 4>.
//  - the other pairs (plane-plane, plane-cylinder, cylinder-cylinder, two cavities) have no single
//    deepest point (line or face contact, or unbounded overlap): make_contact_pair rejects them;
//    use triangle meshes.
// Newton starts from the previous solution of the same pair (ContactPairData, a warm start) or,
// cold, from B's reference point (sphere centre, plane point, axis point) seen along A's height
// axis (polynomial vs implicit), or A's initial (u, v) and its projection on B (polynomial pair).
// A stationary point whose outward normals are not opposed (the bodies overlap beyond the centre
// of curvature, or Newton found the far side) is reported as kWrongSide, not as a contact.
//
// Exact derivatives: contact() is templated on the scalar. With T = ceres::Jet the Newton
// iterations run in double and one final Newton step is taken in T from the converged point: its
// value is unchanged and its derivative part is the implicit-function derivative -J^-1 dr/dq, so
// depth, points, normal and rate carry exact first derivatives with respect to the poses and
// twists. (Second derivatives through nested Jets would need a second step: not provided.)
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "forces/rigid_motion.hpp"
#include "forces/scalar.hpp"

namespace jointload::forces {

enum class Side { kSolid, kCavity };

struct SphereSurface {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Side side = Side::kSolid;
};

struct PlaneSurface {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // outward, unit
};

struct CylinderSurface {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
  double radius = 0.0;
  Side side = Side::kSolid;
};

inline constexpr int kMaxSurfaceDegree = 10;

struct PolynomialSurface {
  int degree = 0;
  // a[p][q] for p + q <= degree, SI (the height in m for u, v in m).
  std::array<std::array<double, kMaxSurfaceDegree + 1>, kMaxSurfaceDegree + 1> a{};
  int height_axis = 1, u_axis = 0, v_axis = 2;
  double outward = 1.0;  // +1: material at h < f; -1: material at h > f
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
  double v_min = -std::numeric_limits<double>::infinity();
  double v_max = std::numeric_limits<double>::infinity();

  bool in_patch(double u, double v) const {
    return u >= u_min && u <= u_max && v >= v_min && v <= v_max;
  }
};

// From coefficients in table order (a00, a01, ..., an0; their count fixes the degree) in a length
// unit of `metres_per_unit` (Engin: cm, 0.01): a_pq is scaled by metres_per_unit^(1 - p - q).
// Throws InputError "<what>: ..." for a count that is no (n+1)(n+2)/2, n > 10, non-finite
// coefficients or axes that are not a permutation of 0, 1, 2.
PolynomialSurface polynomial_surface(const std::vector<double>& coefficients, int height_axis,
                                     int u_axis, int v_axis, double outward, double metres_per_unit,
                                     const std::string& what);

// The same surface translated by `offset` (body frame, m): h = f(u, v) re-expanded about the
// moved origin, g(u, v) = f(u - du, v - dv) + dh (binomially, exact), the patch bounds moved with
// it.
PolynomialSurface moved_surface(const PolynomialSurface& surface, const Eigen::Vector3d& offset);

using Surface = std::variant<SphereSurface, PlaneSurface, CylinderSurface, PolynomialSurface>;
const char* surface_name(const Surface& surface);

struct ContactSolveOptions {
  int max_iterations = 40;
  double tolerance_m = 1e-13;  // Newton stops when the step is below tolerance + 1e-12 |x|
  double max_step_m = 5e-3;    // steps are shortened to this length (trust limit)
  double initial_u_a = 0.0;    // polynomial pair, cold start: A's patch parameters
  double initial_v_a = 0.0;
};

struct ContactPairModel {
  Surface a, b;
  ContactSolveOptions options;
};

// Validates both surfaces and the pairing; throws InputError "<what>: ..." (e.g. "plane vs
// plane has no single deepest point").
ContactPairModel make_contact_pair(const Surface& a, const Surface& b, const std::string& what,
                                   const ContactSolveOptions& options = {});

// Per-pair workspace: the warm start of the Newton solves.
struct ContactPairData {
  bool warm = false;
  std::array<double, 4> parameters{};  // (u_a, v_a) or (u_b, v_b) for polynomial vs implicit;
                                       // (u_a, v_a, u_b, v_b) for two polynomials
  int iterations = 0;                  // of the last solve
};

enum class ContactStatus {
  kOk,
  kOutsideDomain,
  kWrongSide,
  kNotConverged,
  kDegenerate,
  kUnsupported
};
const char* describe(ContactStatus status);

template <typename T>
struct ContactPoint {
  bool touching = false;
  T depth = T(0.0);       // m, > 0 overlapping
  T depth_rate = T(0.0);  // m/s, > 0 approaching
  Vec3<T> normal = Vec3<T>::Zero();
  Vec3<T> point_a = Vec3<T>::Zero(), point_b = Vec3<T>::Zero(), point = Vec3<T>::Zero();
};

// Geometry of the pair at one instant. On a status other than kOk, `out` is not touching.
template <typename T>
ContactStatus contact(const ContactPairModel& model, ContactPairData& data,
                      const RigidPose<T>& pose_a, const RigidTwist<T>& twist_a,
                      const RigidPose<T>& pose_b, const RigidTwist<T>& twist_b,
                      ContactPoint<T>& out);

// Height-field evaluation, exposed for tests and tessellation: f, df/du, df/dv.
template <typename T>
struct HeightValue {
  T f = T(0.0), fu = T(0.0), fv = T(0.0);
};
template <typename T>
HeightValue<T> evaluate(const PolynomialSurface& s, const T& u, const T& v);
// The body-frame point (u, v, f(u, v)) placed on the surface's axes.
template <typename T>
Vec3<T> surface_point(const PolynomialSurface& s, const T& u, const T& v);

}  // namespace jointload::forces

#include "forces/contact_geometry.hxx"
