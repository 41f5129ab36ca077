#include "dynamics/forward_model.hpp"

#include <cmath>
#include <stdexcept>

namespace jointload::dynamics {

int coordinate_count(JointKind kind) {
  switch (kind) {
    case JointKind::Revolute:
    case JointKind::Prismatic:
      return 1;
    case JointKind::Spherical:
      return 3;
    case JointKind::Free:
      return 6;
  }
  return 0;
}

int algebraic_count(ConstraintKind kind) { return kind == ConstraintKind::SurfaceContact ? 5 : 1; }

bool ForwardModel::is_multiplier(int algebraic) const {
  for (const Constraint& c : constraints_)
    if (algebraic == c.first_algebraic) return !c.released;  // released: the gap, a length
  return false;
}

BodyId ForwardModel::add_body(std::string name, double mass, const Matrix3& central_inertia) {
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw std::invalid_argument("dynamics: body '" + name + "': mass must be positive");
  if (body_count() >= kMaxBodies)
    throw std::invalid_argument("dynamics: body '" + name + "': more than " +
                                std::to_string(kMaxBodies) + " bodies");
  const BodyId id{body_count()};
  bodies_.push_back({name, mass, central_inertia, -1});
  mass_centres_.push_back(PointId{static_cast<int>(points_.size())});
  points_.push_back({name + ".G", id, Vector3::Zero()});
  return id;
}

PointId ForwardModel::add_point(std::string name, BodyId body, const Vector3& position) {
  if (body != kGround && (body.index < 0 || body.index >= body_count()))
    throw std::invalid_argument("dynamics: point '" + name + "': unknown body");
  points_.push_back({std::move(name), body, position});
  return PointId{static_cast<int>(points_.size()) - 1};
}

void ForwardModel::check_point(PointId id, const std::string& what) const {
  if (id.index < 0 || id.index >= static_cast<int>(points_.size()))
    throw std::invalid_argument("dynamics: " + what + ": unknown point");
}

int ForwardModel::add_joint(Joint joint) {
  const std::string what = "joint '" + joint.name + "'";
  if (joint.child.index < 0 || joint.child.index >= body_count())
    throw std::invalid_argument("dynamics: " + what + ": unknown child body");
  if (bodies_[joint.child.index].joint >= 0)
    throw std::invalid_argument("dynamics: " + what + ": the child already has a joint");
  if (joint.parent != kGround &&
      (joint.parent.index < 0 || joint.parent.index >= body_count() ||
       bodies_[joint.parent.index].joint < 0 || joint.parent == joint.child))
    throw std::invalid_argument("dynamics: " + what +
                                ": the parent must be ground or a jointed body");
  if (joint.kind == JointKind::Revolute || joint.kind == JointKind::Prismatic) {
    if (!(joint.axis.norm() > 0.0))
      throw std::invalid_argument("dynamics: " + what + ": zero axis");
    joint.axis.normalize();
  }
  if (coordinate_count_ + dynamics::coordinate_count(joint.kind) > kMaxCoordinates)
    throw std::invalid_argument("dynamics: " + what + ": too many coordinates");
  joint.first_coordinate = coordinate_count_;
  coordinate_count_ += dynamics::coordinate_count(joint.kind);
  bodies_[joint.child.index].joint = static_cast<int>(joints_.size());
  joints_.push_back(std::move(joint));
  return joints_.back().first_coordinate;
}

void ForwardModel::add_spring(PointSpring spring) {
  check_point(spring.a, "spring '" + spring.name + "'");
  check_point(spring.b, "spring '" + spring.name + "'");
  springs_.push_back(std::move(spring));
}

void ForwardModel::add_ligament(PointLigament ligament) {
  check_point(ligament.a, "ligament '" + ligament.name + "'");
  check_point(ligament.b, "ligament '" + ligament.name + "'");
  if (!(ligament.law.reference_length_m > 0.0))
    throw std::invalid_argument("dynamics: ligament '" + ligament.name +
                                "': reference length must be positive");
  ligaments_.push_back(std::move(ligament));
}

void ForwardModel::add_coordinate_spring(CoordinateSpring spring) {
  if (spring.coordinate < 0 || spring.coordinate >= coordinate_count_)
    throw std::invalid_argument("dynamics: coordinate spring '" + spring.name +
                                "': unknown coordinate");
  coordinate_springs_.push_back(std::move(spring));
}

void ForwardModel::add_known_load(KnownLoad load) {
  if (!load.value) throw std::invalid_argument("dynamics: load '" + load.name + "': no value");
  if (!load.is_torque) check_point(load.point, "load '" + load.name + "'");
  known_loads_.push_back(std::move(load));
}

void ForwardModel::set_released(int constraint, bool released) {
  Constraint& c = constraints_.at(static_cast<std::size_t>(constraint));
  if (c.kind != ConstraintKind::SurfaceContact)
    throw std::invalid_argument("dynamics: constraint '" + c.name +
                                "': only a surface contact can be released");
  c.released = released;
}

int ForwardModel::add_constraint(Constraint constraint) {
  const std::string what = "constraint '" + constraint.name + "'";
  if (constraint.kind == ConstraintKind::SurfaceContact) {
    for (const HeightPatch* s : {&constraint.surface_a, &constraint.surface_b})
      if (s->body != kGround && (s->body.index < 0 || s->body.index >= body_count()))
        throw std::invalid_argument("dynamics: " + what + ": unknown surface body");
    if (constraint.surface_a.body == constraint.surface_b.body)
      throw std::invalid_argument("dynamics: " + what + ": both surfaces on one body");
    for (const HeightPatch* s : {&constraint.surface_a, &constraint.surface_b})
      if (s->sphere_cap && !(s->cap_radius > 0.0))
        throw std::invalid_argument("dynamics: " + what + ": cap radius must be positive");
  } else if (constraint.kind == ConstraintKind::CoordinateDrive) {
    if (constraint.coordinate < 0 || constraint.coordinate >= coordinate_count_)
      throw std::invalid_argument("dynamics: " + what + ": unknown coordinate");
    if (!constraint.drive) throw std::invalid_argument("dynamics: " + what + ": no drive");
  } else {
    check_point(constraint.point, what);
    if (point(constraint.point).body == kGround)
      throw std::invalid_argument("dynamics: " + what + ": the point must be on a moving body");
  }
  if (constraint.kind == ConstraintKind::SurfaceContact ||
      constraint.kind == ConstraintKind::CoordinateDrive) {
  } else if (constraint.kind == ConstraintKind::PointOnPlane) {
    if (!(constraint.normal.norm() > 0.0))
      throw std::invalid_argument("dynamics: " + what + ": zero normal");
    constraint.normal.normalize();
  } else if (!(constraint.radius > 0.0)) {
    throw std::invalid_argument("dynamics: " + what + ": radius must be positive");
  }
  constraint.first_algebraic = algebraic_count_;
  algebraic_count_ += dynamics::algebraic_count(constraint.kind);
  constraints_.push_back(std::move(constraint));
  return constraints_.back().first_algebraic;
}

void ForwardModel::add_force_element(std::shared_ptr<const ForceElement> element) {
  if (!element) throw std::invalid_argument("dynamics: null force element");
  const std::string what = "force element '" + element->name() + "'";
  if (element->body_count() < 1 || element->body_count() > kMaxElementBodies)
    throw std::invalid_argument("dynamics: " + what + ": 1 to " +
                                std::to_string(kMaxElementBodies) + " bodies");
  for (BodyId b : element->bodies())
    if (b != kGround && (b.index < 0 || b.index >= body_count()))
      throw std::invalid_argument("dynamics: " + what + ": unknown body");
  force_elements_.push_back(std::move(element));
}

void ForwardModel::check_complete() const {
  for (const ForwardBody& b : bodies_)
    if (b.joint < 0) throw std::invalid_argument("dynamics: body '" + b.name + "' has no joint");
}

}  // namespace jointload::dynamics
