#include "dynamics/mesh_contact_element.hpp"

#include <stdexcept>

#include "common/error.hpp"

namespace jointload::dynamics {

MeshContactElement::MeshContactElement(std::string name, std::vector<kane::BodyId> bodies,
                                       std::shared_ptr<const forces::MeshCollisionModel> mesh,
                                       MeshContactPartner partner, forces::ContactLaw law)
    : JetForceElement<MeshContactElement, 2>(std::move(name), std::move(bodies)),
      mesh_(std::move(mesh)),
      partner_(std::move(partner)),
      law_(law) {
  if (body_count() != 2)
    throw std::invalid_argument("dynamics: mesh contact '" + this->name() + "': expected 2 bodies");
  if (this->bodies()[0] == this->bodies()[1])
    throw std::invalid_argument("dynamics: mesh contact '" + this->name() +
                                "': both surfaces on one body");
  if (!mesh_) throw std::invalid_argument("dynamics: mesh contact '" + this->name() + "': no mesh");
  if (const auto* other =
          std::get_if<std::shared_ptr<const forces::MeshCollisionModel>>(&partner_)) {
    if (!*other)
      throw std::invalid_argument("dynamics: mesh contact '" + this->name() + "': no partner mesh");
  } else if (std::holds_alternative<forces::PolynomialSurface>(
                 std::get<forces::Surface>(partner_))) {
    throw InputError(this->name() +
                     ": mesh vs polynomial surface: tessellate the surface (forces::tessellate) "
                     "and pair the two meshes");
  }
  forces::validate(law_, this->name());
}

const forces::MeshContact& MeshContactElement::query(
    const std::array<forces::RigidPose<double>, 2>& poses,
    const std::array<forces::RigidTwist<double>, 2>& twists) const {
  bool same = queried_;
  for (int i = 0; i < 2 && same; ++i)
    same = poses[i].rotation == last_poses_[i].rotation &&
           poses[i].translation == last_poses_[i].translation &&
           twists[i].angular == last_twists_[i].angular &&
           twists[i].linear == last_twists_[i].linear;
  if (same) return contact_;
  if (const auto* other = std::get_if<std::shared_ptr<const forces::MeshCollisionModel>>(&partner_))
    contact_ =
        forces::mesh_contact(*mesh_, **other, data_, poses[0], twists[0], poses[1], twists[1]);
  else
    contact_ = forces::mesh_contact(*mesh_, std::get<forces::Surface>(partner_), poses[0],
                                    twists[0], poses[1], twists[1]);
  last_poses_ = poses;
  last_twists_ = twists;
  queried_ = true;
  return contact_;
}

}  // namespace jointload::dynamics
