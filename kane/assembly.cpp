#include "kane/assembly.hpp"

#include <cassert>

namespace jointload::kane {
namespace {

// Components in `frame` -> N components at this instant.
Vector3 to_ground(const Data& data, BodyId frame, const Vector3& components) {
  if (frame == kGround) return components;
  return data.motion[frame.index].rotation * components;
}

// Adds `sign` times the wrench (force, moment about N's origin) to body `body`'s rows.
template <typename Target>
void add_wrench(Target&& rows, BodyId body, double sign, const Vector3& force,
                const Vector3& moment) {
  if (body == kGround) return;
  rows.template segment<3>(6 * body.index) += sign * force;
  rows.template segment<3>(6 * body.index + 3) += sign * moment;
}

// Adds speed r's share from one body's rows first .. first + kRows - 1 (kRows = 3: the body's
// force rows only, as a translation has w_r = 0) to F_r, F*_r and row r of A.
template <int kRows>
void add_generalized_forces(Data& data, int r, int first, int unknown_count) {
  const Eigen::Matrix<double, kRows, 1> twist =
      data.partial_twist.row(r).template segment<kRows>(first).transpose();
  data.generalized_active_known(r) += twist.dot(data.known_wrench.template segment<kRows>(first));
  data.generalized_inertia(r) += twist.dot(data.inertia_wrench.template segment<kRows>(first));
  for (int k = 0; k < unknown_count; ++k)
    data.system_matrix(r, k) +=
        twist.dot(data.unknown_wrench.col(k).template segment<kRows>(first));
}

}  // namespace

void set_body_motion(const Model& model, Data& data, BodyId body, const BodyMotion& motion) {
  assert(body.index >= 0 && body.index < model.body_count());
  (void)model;
  data.motion[body.index] = motion;
}

void set_point_position(const Model& model, Data& data, PointId point, const Vector3& position) {
  assert(point.index >= 0 && point.index < model.point_count());
  (void)model;
  data.point_position[point.index] = position;
}

void set_known_load(const Model& model, Data& data, LoadId load, const Vector3& value,
                    BodyId frame) {
  assert(load.index >= 0 && load.index < model.load_count());
  assert(model.load(load).magnitude == Magnitude::Known);
  assert(frame.index >= -1 && frame.index < model.body_count());
  (void)model;
  data.load_vector[load.index] = value;
  data.load_vector_frame[load.index] = frame;
}

void set_load_direction(const Model& model, Data& data, LoadId load, const Vector3& direction,
                        BodyId frame) {
  assert(load.index >= 0 && load.index < model.load_count());
  assert(model.load(load).magnitude != Magnitude::Known);
  assert(frame.index >= -1 && frame.index < model.body_count());
  assert(direction.norm() > 0.0);
  (void)model;
  data.load_vector[load.index] = direction.normalized();
  data.load_vector_frame[load.index] = frame;
}

void set_dependent_load(const Model& model, Data& data, LoadId load, double known) {
  assert(load.index >= 0 && load.index < model.load_count());
  const int row = model.load(load).dependent_index;
  assert(row >= 0);
  data.dependent_known(row) = known;
  data.dependent_coefficient.row(row).setZero();
}

void set_dependent_coefficient(const Model& model, Data& data, LoadId load, UnknownId unknown,
                               double coefficient) {
  assert(load.index >= 0 && load.index < model.load_count());
  assert(unknown.index >= 0 && unknown.index < model.unknown_count());
  const int row = model.load(load).dependent_index;
  assert(row >= 0);
  data.dependent_coefficient(row, unknown.index) = coefficient;
}

void assemble(const Model& model, Data& data) {
  const int body_count = model.body_count();
  const int speed_count = model.speed_count();
  const int unknown_count = model.unknown_count();

  // Points and load vectors in N.
  for (int p = 0; p < model.point_count(); ++p) {
    const BodyId body = model.point(PointId{p}).body;
    data.point_in_ground[p] =
        body == kGround ? data.point_position[p]
                        : Vector3(data.motion[body.index].position +
                                  data.motion[body.index].rotation * data.point_position[p]);
  }
  for (int l = 0; l < model.load_count(); ++l) {
    data.load_in_ground[l] = to_ground(data, data.load_vector_frame[l], data.load_vector[l]);
  }

  // Partial velocities (at N's origin) and partial angular velocities of every body.
  data.partial_twist.setZero(speed_count, 6 * body_count);
  for (int r = 0; r < speed_count; ++r) {
    const Speed& speed = model.speed(SpeedId{r});
    const Vector3 axis = to_ground(data, speed.axis.frame, speed.axis.components);
    Vector3 v_origin = axis;  // translation: v_r = axis everywhere, w_r = 0
    Vector3 w = Vector3::Zero();
    if (speed.kind == SpeedKind::Rotation) {  // v_r(O) = axis x (O - P) = P x axis
      v_origin = data.point_in_ground[speed.through.index].cross(axis);
      w = axis;
    }
    for (const BodyId body : speed.bodies) {
      data.partial_twist.row(r).segment<3>(6 * body.index) = v_origin;
      data.partial_twist.row(r).segment<3>(6 * body.index + 3) = w;
    }
  }

  // Wrenches about N's origin: gravity, known, dependent and unit unknown loads; inertia.
  data.known_wrench.setZero(6 * body_count);
  data.unknown_wrench.setZero(6 * body_count, unknown_count);
  data.inertia_wrench.setZero(6 * body_count);
  for (int b = 0; b < body_count; ++b) {
    const Body& body = model.body(BodyId{b});
    const BodyMotion& m = data.motion[b];
    const Vector3 weight = body.mass * model.gravity();
    add_wrench(data.known_wrench, BodyId{b}, 1.0, weight, m.position.cross(weight));

    const Matrix3 inertia = m.rotation * body.central_inertia * m.rotation.transpose();
    const Vector3 r_star = -body.mass * m.acceleration;
    const Vector3 t_star = -(inertia * m.angular_acceleration +
                             m.angular_velocity.cross(inertia * m.angular_velocity));
    add_wrench(data.inertia_wrench, BodyId{b}, 1.0, r_star, m.position.cross(r_star) + t_star);
  }
  for (int l = 0; l < model.load_count(); ++l) {
    const Load& load = model.load(LoadId{l});
    const Vector3& vector = data.load_in_ground[l];  // value (known) or unit direction
    Vector3 force = Vector3::Zero();
    Vector3 moment = vector;
    if (load.kind == LoadKind::Force) {
      force = vector;
      moment = data.point_in_ground[load.point.index].cross(vector);
    }
    switch (load.magnitude) {
      case Magnitude::Known:
        add_wrench(data.known_wrench, load.on, 1.0, force, moment);
        add_wrench(data.known_wrench, load.reaction_on, -1.0, force, moment);
        break;
      case Magnitude::Unknown: {
        auto column = data.unknown_wrench.col(load.unknown.index);
        add_wrench(column, load.on, 1.0, force, moment);
        add_wrench(column, load.reaction_on, -1.0, force, moment);
        break;
      }
      case Magnitude::Dependent: {
        const int row = load.dependent_index;
        const double known = data.dependent_known(row);
        add_wrench(data.known_wrench, load.on, known, force, moment);
        add_wrench(data.known_wrench, load.reaction_on, -known, force, moment);
        for (int k = 0; k < unknown_count; ++k) {
          const double c = data.dependent_coefficient(row, k);
          if (c == 0.0) continue;
          auto column = data.unknown_wrench.col(k);
          add_wrench(column, load.on, c, force, moment);
          add_wrench(column, load.reaction_on, -c, force, moment);
        }
        break;
      }
    }
  }

  // F_r = sum over the bodies u_r moves of v_r . R + w_r . T, F*_r likewise, A x = b. Only the
  // (speed, body) blocks that are not zero by construction are multiplied: a speed moves few of
  // the bodies, and a translation has w_r = 0 (bench/kane_frame.cpp: assembly of the Outten
  // model 670 -> 505 ns against the dense product).
  data.generalized_active_known.setZero(speed_count);
  data.generalized_inertia.setZero(speed_count);
  data.system_matrix.setZero(speed_count, unknown_count);
  for (int r = 0; r < speed_count; ++r) {
    const Speed& speed = model.speed(SpeedId{r});
    for (const BodyId body : speed.bodies) {
      if (speed.kind == SpeedKind::Rotation)
        add_generalized_forces<6>(data, r, 6 * body.index, unknown_count);
      else
        add_generalized_forces<3>(data, r, 6 * body.index, unknown_count);
    }
  }
  data.system_rhs = -(data.generalized_active_known + data.generalized_inertia);
}

Vector3 partial_angular_velocity(const Data& data, SpeedId speed, BodyId body) {
  if (body == kGround) return Vector3::Zero();
  return data.partial_twist.row(speed.index).segment<3>(6 * body.index + 3).transpose();
}

Vector3 partial_velocity(const Data& data, SpeedId speed, BodyId body,
                         const Vector3& point_in_ground) {
  if (body == kGround) return Vector3::Zero();
  const Vector3 v_origin =
      data.partial_twist.row(speed.index).segment<3>(6 * body.index).transpose();
  return v_origin + partial_angular_velocity(data, speed, body).cross(point_in_ground);
}

}  // namespace jointload::kane
