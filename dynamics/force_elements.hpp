#pragma once
// The force elements of dynamics/force_element.hpp that any model can use:
//
//  BundleElement<NB> — a ligament (forces/ligament_law.hpp: Blankevoort toe region, linear
//    variant, quadratic laws, damping along the bundle) or a linear spring (forces/spring.hpp:
//    tension-only or two-way) from an origin point on body slot 0 to an insertion point on slot 1,
//    straight or wrapped over a cylinder or ellipsoid (forces/wrapping.hpp) fixed on slot
//    `obstacle_slot` (NB = 3: a third body, e.g. Rahman's LUCL from humerus to ulna over the radial
//    head; NB = 2: an obstacle on one of the two). The tension T (>= 0 for ligaments) acts on the
//    origin as -T direction_origin, on the insertion as -T direction_insertion, and on the obstacle
//    as +T direction_origin at T1 and +T direction_insertion at T2 (the straight end segments'
//    pulls, frictionless: the path is a geodesic). Stored energy: the law's elastic energy at L;
//    dissipated power (T - F(L)) Ldot (damping and the no-push clamp, never negative).
//  ContactElement — deformable contact (forces/contact_law.hpp: Adams IMPACT / Hunt-Crossley)
//    between surface A on slot 0 and surface B on slot 1 (forces/contact_geometry.hpp: spheres,
//    planes, cylinders, polynomial patches): F n on A and -F n on B at the contact point, F the
//    law's force at the depth and depth rate. Stored k delta^(n+1) / (n + 1); dissipated
//    (F - k delta^n) deltadot. A pair whose geometry has no contact (separated, outside a patch,
//    wrong side) carries nothing.
//
// Points and surfaces are given in their body's frame: from G in body axes (as ForwardPoint).
// Conventions as forces/: SI, tension pulls, a contact pushes.
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>

#include "dynamics/force_element.hpp"
#include "forces/contact_geometry.hpp"
#include "forces/contact_law.hpp"
#include "forces/ligament_law.hpp"
#include "forces/spring.hpp"
#include "forces/wrapping.hpp"

namespace jointload::dynamics {

using BundleLaw = std::variant<forces::LigamentLaw, forces::LinearSpring>;
using WrapObstacle = std::variant<std::monostate, forces::WrapCylinder, forces::WrapEllipsoid>;

template <typename T>
forces::BundleTension<T> bundle_tension(const BundleLaw& law, const T& length, const T& rate) {
  if (const auto* ligament = std::get_if<forces::LigamentLaw>(&law))
    return forces::ligament_tension(*ligament, length, rate);
  return forces::spring_tension(std::get<forces::LinearSpring>(law), length, rate);
}
double bundle_elastic_energy(const BundleLaw& law, double length);

struct BundleGeometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();     // body slot 0 frame
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  // body slot 1 frame
  WrapObstacle obstacle;                                // in the frame of slot obstacle_slot
  int obstacle_slot = 0;
};

// The path of a bundle at given poses (for outputs and tests): length, and whether it wraps.
// A path that cannot be built (an end inside the obstacle, no convergence) throws
// std::runtime_error naming the bundle; inside the dynamics (throw_on_failure = false) its length
// is NaN instead, so that a Newton iterate straying there is rejected and the step retried in
// halves (numerics/newmark.hpp) rather than the run aborted.
template <typename T>
forces::WrapPath<T> bundle_path(const BundleGeometry& g, forces::EllipsoidWrapData& wrap_data,
                                const forces::RigidPose<T>& origin_pose,
                                const forces::RigidPose<T>& insertion_pose,
                                const forces::RigidPose<T>& obstacle_pose, const std::string& what,
                                bool throw_on_failure = true);

template <int NB>
class BundleElement : public JetForceElement<BundleElement<NB>, NB> {
 public:
  static_assert(NB == 2 || NB == 3);
  // bodies: (origin body, insertion body[, obstacle body]). Throws InputError for a bad law or
  // obstacle, std::invalid_argument for a body list of the wrong size.
  BundleElement(std::string name, std::vector<kane::BodyId> bodies, BundleLaw law,
                BundleGeometry geometry);
  const BundleLaw& law() const { return law_; }
  const BundleGeometry& geometry() const { return geometry_; }

  template <typename T>
  void loads(double t, const std::array<forces::RigidPose<T>, NB>& poses,
             const std::array<forces::RigidTwist<T>, NB>& twists,
             std::array<forces::Vec3<T>, NB>& force, std::array<forces::Vec3<T>, NB>& moment,
             ElementLoads* books) const;

 private:
  BundleLaw law_;
  BundleGeometry geometry_;
  mutable forces::EllipsoidWrapData wrap_data_;
};

class ContactElement : public JetForceElement<ContactElement, 2> {
 public:
  // bodies: (A's body, B's body). Throws InputError for a bad law or pairing.
  ContactElement(std::string name, std::vector<kane::BodyId> bodies, forces::ContactPairModel pair,
                 forces::ContactLaw law);
  const forces::ContactPairModel& pair() const { return pair_; }
  const forces::ContactLaw& law() const { return law_; }

  template <typename T>
  void loads(double t, const std::array<forces::RigidPose<T>, 2>& poses,
             const std::array<forces::RigidTwist<T>, 2>& twists,
             std::array<forces::Vec3<T>, 2>& force, std::array<forces::Vec3<T>, 2>& moment,
             ElementLoads* books) const;

  // Depth of the last value evaluation [m] (negative: gap), for outputs.
  double last_depth() const { return last_depth_; }

 private:
  forces::ContactPairModel pair_;
  forces::ContactLaw law_;
  mutable forces::ContactPairData data_;
  mutable double last_depth_ = 0.0;
};

// ----------------------------------------------------------------------------------------------

template <typename T>
forces::WrapPath<T> bundle_path(const BundleGeometry& g, forces::EllipsoidWrapData& wrap_data,
                                const forces::RigidPose<T>& origin_pose,
                                const forces::RigidPose<T>& insertion_pose,
                                const forces::RigidPose<T>& obstacle_pose, const std::string& what,
                                bool throw_on_failure) {
  const forces::Vec3<T> p = origin_pose.to_world(g.origin);
  const forces::Vec3<T> q = insertion_pose.to_world(g.insertion);
  forces::WrapPath<T> path;
  forces::WrapStatus status = forces::WrapStatus::kOk;
  if (const auto* c = std::get_if<forces::WrapCylinder>(&g.obstacle)) {
    status = forces::wrap_cylinder(*c, obstacle_pose, p, q, path);
  } else if (const auto* e = std::get_if<forces::WrapEllipsoid>(&g.obstacle)) {
    status = forces::wrap_ellipsoid(*e, wrap_data, obstacle_pose, p, q, path);
  } else {
    const forces::Vec3<T> d = q - p;
    path.length = d.norm();
    path.origin = p;
    path.insertion = q;
    path.tangent_origin = q;
    path.tangent_insertion = p;
    path.direction_origin = -d / path.length;
    path.direction_insertion = d / path.length;
  }
  if (status != forces::WrapStatus::kOk) {
    if (throw_on_failure)
      throw std::runtime_error("bundle '" + what + "': " + forces::describe(status));
    path.wraps = false;
    path.length = T(std::numeric_limits<double>::quiet_NaN());
  }
  return path;
}

template <int NB>
BundleElement<NB>::BundleElement(std::string name, std::vector<kane::BodyId> bodies, BundleLaw law,
                                 BundleGeometry geometry)
    : JetForceElement<BundleElement<NB>, NB>(std::move(name), std::move(bodies)),
      law_(std::move(law)),
      geometry_(std::move(geometry)) {
  if (this->body_count() != NB)
    throw std::invalid_argument("dynamics: bundle '" + this->name() + "': expected " +
                                std::to_string(NB) + " bodies");
  if (geometry_.obstacle_slot < 0 || geometry_.obstacle_slot >= NB)
    throw std::invalid_argument("dynamics: bundle '" + this->name() + "': bad obstacle slot");
  if (const auto* l = std::get_if<forces::LigamentLaw>(&law_)) forces::validate(*l, this->name());
  if (const auto* s = std::get_if<forces::LinearSpring>(&law_)) forces::validate(*s, this->name());
  if (const auto* c = std::get_if<forces::WrapCylinder>(&geometry_.obstacle))
    forces::validate(*c, this->name());
  if (const auto* e = std::get_if<forces::WrapEllipsoid>(&geometry_.obstacle))
    forces::validate(*e, this->name());
}

template <int NB>
template <typename T>
void BundleElement<NB>::loads(double, const std::array<forces::RigidPose<T>, NB>& poses,
                              const std::array<forces::RigidTwist<T>, NB>& twists,
                              std::array<forces::Vec3<T>, NB>& force,
                              std::array<forces::Vec3<T>, NB>& moment, ElementLoads* books) const {
  const int o = geometry_.obstacle_slot;
  const forces::WrapPath<T> path =
      bundle_path(geometry_, wrap_data_, poses[0], poses[1], poses[o], this->name(), false);
  if (!std::isfinite(forces::value_of(path.length))) {  // no path: reject this state (above)
    for (int i = 0; i < NB; ++i) {
      force[i].setConstant(T(std::numeric_limits<double>::quiet_NaN()));
      moment[i] = force[i];
    }
    if (books) books->magnitude_N = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const forces::Vec3<T> vp = twists[0].point_velocity(poses[0], path.origin);
  const forces::Vec3<T> vq = twists[1].point_velocity(poses[1], path.insertion);
  const T rate = path.wraps ? forces::path_length_rate(path, poses[o], twists[o], vp, vq)
                            : path.direction_insertion.dot(vq - vp);
  const forces::BundleTension<T> t = bundle_tension(law_, path.length, rate);
  for (int i = 0; i < NB; ++i) {
    force[i].setZero();
    moment[i].setZero();
  }
  const auto add = [&](int slot, const forces::Vec3<T>& at, const forces::Vec3<T>& f) {
    force[slot] += f;
    moment[slot] += (at - poses[slot].translation).cross(f);
  };
  add(0, path.origin, -t.tension * path.direction_origin);
  add(1, path.insertion, -t.tension * path.direction_insertion);
  if (path.wraps) {
    add(o, path.tangent_origin, t.tension * path.direction_origin);
    add(o, path.tangent_insertion, t.tension * path.direction_insertion);
  }
  if (books) {
    // Slack or clamped tension-only bundle: tension exactly zero around here (derivatives too).
    const auto* spring = std::get_if<forces::LinearSpring>(&law_);
    const bool tension_only = !spring || spring->mode == forces::SpringMode::kTensionOnly;
    books->inactive = tension_only && (!t.taut || t.clamped);
    const double length = forces::value_of(path.length);
    books->stored_energy_J = bundle_elastic_energy(law_, length);
    books->dissipated_power_W =
        (forces::value_of(t.tension) - forces::value_of(t.elastic)) * forces::value_of(rate);
    books->magnitude_N = forces::value_of(t.tension);
  }
}

template <typename T>
void ContactElement::loads(double, const std::array<forces::RigidPose<T>, 2>& poses,
                           const std::array<forces::RigidTwist<T>, 2>& twists,
                           std::array<forces::Vec3<T>, 2>& force,
                           std::array<forces::Vec3<T>, 2>& moment, ElementLoads* books) const {
  forces::ContactPoint<T> c;
  const forces::ContactStatus status =
      forces::contact(pair_, data_, poses[0], twists[0], poses[1], twists[1], c);
  for (int i = 0; i < 2; ++i) {
    force[i].setZero();
    moment[i].setZero();
  }
  if (books) {
    books->stored_energy_J = 0.0;
    books->dissipated_power_W = 0.0;
    books->magnitude_N = 0.0;
    last_depth_ = status == forces::ContactStatus::kOk ? forces::value_of(c.depth) : 0.0;
  }
  if (status != forces::ContactStatus::kOk || !c.touching) {
    if (books) books->inactive = true;  // separated (or no contact geometry): nothing nearby
    return;
  }
  const forces::ContactForce<T> f = forces::contact_force(law_, c.depth, c.depth_rate);
  const forces::Vec3<T> on_a = f.force * c.normal;
  force[0] = on_a;
  moment[0] = (c.point - poses[0].translation).cross(on_a);
  force[1] = -on_a;
  moment[1] = -(c.point - poses[1].translation).cross(on_a);
  if (books) {
    books->stored_energy_J = forces::value_of(forces::contact_elastic_energy(law_, c.depth));
    books->dissipated_power_W =
        (forces::value_of(f.force) - forces::value_of(f.elastic)) * forces::value_of(c.depth_rate);
    books->magnitude_N = forces::value_of(f.force);
  }
}

}  // namespace jointload::dynamics
