#pragma once
// dynamics::MeshContactElement — deformable contact (forces/contact_law.hpp: Adams IMPACT /
// Hunt-Crossley) between a triangle mesh (forces/triangle_mesh.hpp, e.g. an STL bone or cartilage
// surface) on body slot 0 and another mesh or an analytic sphere, plane or cylinder on slot 1,
// through forces/mesh_contact.hpp (FCL for mesh pairs). Any model can add it
// (ForwardModel::add_force_element).
//
// Loads (conventions of ContactElement in force_elements.hpp): F n on A and -F n on B at the
// midpoint of the contact points, F the law's force at the depth and depth rate; stored
// k delta^(n+1) / (n + 1), dissipated (F - k delta^n) deltadot. No contact (separated, or edge-edge
// crossings with no vertex inside: mesh_contact.hpp) carries nothing.
//
// Derivatives (the choice here). The mesh query runs in double and picks the contact's features;
// the depth, depth rate, normal and points are then evaluated again in the element's scalar (a
// Jet in the Jacobian pass) with those features: against a sphere, plane or cylinder the deepest
// vertex (fixed in A) and B's exact signed distance of it, so the Jacobian is exact; against a
// mesh the features (vertex, closest point, normal) held fixed in their bodies
// (forces::frozen_depth), which gives the depth's first derivatives exactly (the features are
// stationary) but those of the normal only as the features' rigid motion: the damping term's
// position derivatives are then approximate (a Newton Jacobian; the values are exact). Which
// vertex is deepest can switch between steps: the depth stays continuous (a maximum over
// vertices), its derivative jumps at the mesh's resolution.
//
// Workspace: the FCL objects and candidate lists (forces::MeshPairData) and the last double
// query, reused by the Jacobian pass of the same state, in mutable members (single-threaded use,
// as the other elements).
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "dynamics/force_element.hpp"
#include "forces/contact_geometry.hpp"
#include "forces/contact_law.hpp"
#include "forces/mesh_contact.hpp"

namespace jointload::dynamics {

using MeshContactPartner =
    std::variant<std::shared_ptr<const forces::MeshCollisionModel>, forces::Surface>;

class MeshContactElement : public JetForceElement<MeshContactElement, 2> {
 public:
  // bodies: (the mesh's body, the partner's body). The partner is a mesh or a sphere, plane or
  // cylinder surface. Throws InputError for a bad law or a polynomial partner (tessellate it:
  // forces::tessellate), std::invalid_argument for a bad body list or a null mesh.
  MeshContactElement(std::string name, std::vector<kane::BodyId> bodies,
                     std::shared_ptr<const forces::MeshCollisionModel> mesh,
                     MeshContactPartner partner, forces::ContactLaw law);
  const forces::ContactLaw& law() const { return law_; }

  template <typename T>
  void loads(double t, const std::array<forces::RigidPose<T>, 2>& poses,
             const std::array<forces::RigidTwist<T>, 2>& twists,
             std::array<forces::Vec3<T>, 2>& force, std::array<forces::Vec3<T>, 2>& moment,
             ElementLoads* books) const;

  // The last double query (depth, points, vertex counts), for outputs and tests.
  const forces::MeshContact& last_contact() const { return contact_; }

 private:
  // Runs the double query unless the poses and twists are those of the last one.
  const forces::MeshContact& query(const std::array<forces::RigidPose<double>, 2>& poses,
                                   const std::array<forces::RigidTwist<double>, 2>& twists) const;

  std::shared_ptr<const forces::MeshCollisionModel> mesh_;
  MeshContactPartner partner_;
  forces::ContactLaw law_;
  mutable forces::MeshPairData data_;
  mutable forces::MeshContact contact_;
  mutable bool queried_ = false;
  mutable std::array<forces::RigidPose<double>, 2> last_poses_{};
  mutable std::array<forces::RigidTwist<double>, 2> last_twists_{};
};

// ----------------------------------------------------------------------------------------------

template <typename T>
void MeshContactElement::loads(double, const std::array<forces::RigidPose<T>, 2>& poses,
                               const std::array<forces::RigidTwist<T>, 2>& twists,
                               std::array<forces::Vec3<T>, 2>& force,
                               std::array<forces::Vec3<T>, 2>& moment, ElementLoads* books) const {
  std::array<forces::RigidPose<double>, 2> pose_values;
  std::array<forces::RigidTwist<double>, 2> twist_values;
  for (int i = 0; i < 2; ++i) {
    for (int r = 0; r < 3; ++r) {
      pose_values[i].translation[r] = forces::value_of(poses[i].translation[r]);
      twist_values[i].angular[r] = forces::value_of(twists[i].angular[r]);
      twist_values[i].linear[r] = forces::value_of(twists[i].linear[r]);
      for (int c = 0; c < 3; ++c)
        pose_values[i].rotation(r, c) = forces::value_of(poses[i].rotation(r, c));
    }
  }
  const forces::MeshContact& c = query(pose_values, twist_values);
  for (int i = 0; i < 2; ++i) {
    force[i].setZero();
    moment[i].setZero();
  }
  if (books) {
    books->stored_energy_J = 0.0;
    books->dissipated_power_W = 0.0;
    books->magnitude_N = 0.0;
  }
  if (!c.touching) return;
  const forces::Vec3<T> pa = poses[0].to_world(c.point_a_body);
  forces::Vec3<T> pb = pa, n = forces::Vec3<T>::Zero();
  T depth = T(0.0);
  if (const auto* surface = std::get_if<forces::Surface>(&partner_)) {
    // The deepest vertex, fixed in A, against B's exact signed distance (mesh_contact.hpp).
    bool ok = true;
    std::visit(
        [&](const auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (!std::is_same_v<Shape, forces::PolynomialSurface>) {
            const forces::detail::Distance<T> d =
                forces::detail::signed_distance(shape, poses[1].to_body(pa));
            ok = d.ok;
            depth = -d.phi;
            n = poses[1].rotate_to_world(d.grad);
            pb = pa + depth * n;
          }
        },
        *surface);
    if (!ok) return;
  } else {
    // Mesh pair: the features moved rigidly with their bodies (forces::frozen_depth).
    pb = poses[1].to_world(c.point_b_body);
    n = c.normal_on_b ? poses[1].rotate_to_world(c.normal_body)
                      : poses[0].rotate_to_world(c.normal_body);
    depth = (pb - pa).dot(n);
  }
  const T rate =
      n.dot(twists[1].point_velocity(poses[1], pb) - twists[0].point_velocity(poses[0], pa));
  const forces::ContactForce<T> f = forces::contact_force(law_, depth, rate);
  const forces::Vec3<T> point = T(0.5) * (pa + pb);
  const forces::Vec3<T> on_a = f.force * n;
  force[0] = on_a;
  moment[0] = (point - poses[0].translation).cross(on_a);
  force[1] = -on_a;
  moment[1] = -(point - poses[1].translation).cross(on_a);
  if (books) {
    books->stored_energy_J = forces::value_of(forces::contact_elastic_energy(law_, depth));
    books->dissipated_power_W =
        (forces::value_of(f.force) - forces::value_of(f.elastic)) * forces::value_of(rate);
    books->magnitude_N = forces::value_of(f.force);
  }
}

}  // namespace jointload::dynamics
