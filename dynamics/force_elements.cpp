#include "dynamics/force_elements.hpp"

#include <stdexcept>

namespace jointload::dynamics {

double bundle_elastic_energy(const BundleLaw& law, double length) {
  if (const auto* ligament = std::get_if<forces::LigamentLaw>(&law))
    return forces::ligament_elastic_energy(*ligament, length);
  return forces::spring_elastic_energy(std::get<forces::LinearSpring>(law), length);
}

ContactElement::ContactElement(std::string name, std::vector<kane::BodyId> bodies,
                               forces::ContactPairModel pair, forces::ContactLaw law)
    : JetForceElement<ContactElement, 2>(std::move(name), std::move(bodies)),
      pair_(std::move(pair)),
      law_(law) {
  if (body_count() != 2)
    throw std::invalid_argument("dynamics: contact '" + this->name() + "': expected 2 bodies");
  if (this->bodies()[0] == this->bodies()[1])
    throw std::invalid_argument("dynamics: contact '" + this->name() +
                                "': both surfaces on one body");
  forces::validate(law_, this->name());
}

}  // namespace jointload::dynamics
