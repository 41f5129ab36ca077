#include "lowerlimb/knee_elements.hpp"

#include <cmath>

#include "lowerlimb/compartment_split.hpp"
#include "lowerlimb/conventions.hpp"
#include "lowerlimb/patella.hpp"

namespace jointload::lowerlimb {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using kin::Channel;

// Acceleration of a point at body-fixed offset u (N components) of a body with w, alpha.
Vector3d rigid_acceleration(const Vector3d& w, const Vector3d& alpha, const Vector3d& u) {
  return alpha.cross(u) + w.cross(w.cross(u));
}

Vector3d point_from_mass_centre(const model::Builder& b, kane::PointId point) {
  return b.model().kane.point(point).position;
}

class RegistrationMotion : public model::FrameElement {
 public:
  RegistrationMotion(const YamlNode& spec, model::Builder& b, const RegistrationContext& context)
      : kinematics_(context.kinematics),
        mirror_(mirror_for(context.subject.side, context.subject.facing)),
        fluoroscope_rotation_rad_(context.subject.fluoroscope_rotation_deg * M_PI / 180.0) {
    tibia_ = b.body(spec.child("tibia"));
    femur_ = b.body(spec.child("femur"));
    const kane::PointId pivot = b.point(spec.child("pivot"));
    const kane::PointId tibial_centroid = b.point(spec.child("tibial_centroid"));
    const kane::PointId femoral_centroid = b.point(spec.child("femoral_centroid"));
    if (b.model().kane.point(pivot).body != tibia_ ||
        b.model().kane.point(tibial_centroid).body != tibia_)
      spec.fail("pivot and tibial_centroid must be points of the tibia");
    if (b.model().kane.point(femoral_centroid).body != femur_)
      spec.fail("femoral_centroid must be a point of the femur");
    pivot_from_g_ = point_from_mass_centre(b, pivot);
    tibial_centroid_from_pivot_ = point_from_mass_centre(b, tibial_centroid) - pivot_from_g_;
    femoral_centroid_from_g_ = point_from_mass_centre(b, femoral_centroid);
    model::QuantityLayout& q = b.model().quantities;
    flexion_ = q.add("flexion", model::Dimension::Angle);
    medial_ap_ = q.add("contact_medial_ap", model::Dimension::Length);
    lateral_ap_ = q.add("contact_lateral_ap", model::Dimension::Length);
    ligament_angle_ = q.add("patellar_ligament_angle", model::Dimension::Angle);
    tilt_ = q.add("patella_tilt", model::Dimension::Angle);
    if (kinematics_.has_contact_ml()) {
      medial_ml_ = q.add("contact_medial_ml", model::Dimension::Length);
      lateral_ml_ = q.add("contact_lateral_ml", model::Dimension::Length);
    }
  }

  bool before_solve(const model::Model& model, model::Data& data, double t) const override {
    kin::KinematicsState s;
    kinematics_.evaluate(t, s);
    kane::BodyMotion tibia, femur;
    motion(s, tibia, femur);
    kane::set_body_motion(model.kane, data.kane, tibia_, tibia);
    kane::set_body_motion(model.kane, data.kane, femur_, femur);
    data.quantity(flexion_) = s.flexion.value;
    data.quantity(medial_ap_) = s[Channel::ContactMedialAp].value;
    data.quantity(lateral_ap_) = s[Channel::ContactLateralAp].value;
    data.quantity(ligament_angle_) = s[Channel::PatellarLigamentAngle].value;
    data.quantity(tilt_) = s[Channel::PatellaTilt].value;
    if (medial_ml_ >= 0) {
      // Image-frame Tib 3 components, mirrored like femur_pos_z onto canonical + lateral.
      double medial = 0.0, lateral = 0.0;
      kinematics_.contact_ml(t, medial, lateral);
      data.quantity(medial_ml_) = mirror_.component_sign(2) * medial;
      data.quantity(lateral_ml_) = mirror_.component_sign(2) * lateral;
    }
    const bool finite = std::isfinite(s.flexion.value) && tibia.rotation.allFinite() &&
                        femur.acceleration.allFinite() && femur.angular_acceleration.allFinite();
    if (!finite) data.status.model_message = "the fitted kinematics are not finite";
    return finite;
  }

 private:
  void motion(const kin::KinematicsState& s, kane::BodyMotion& tib, kane::BodyMotion& fem) const {
    // Tibia in N: space-fixed 1-2-3, the fluoroscope rotation added to the N3 angle.
    const Channel rot[3] = {Channel::TibiaRotN1, Channel::TibiaRotN2, Channel::TibiaRotN3};
    kane::Vector3 angles, rates, accelerations;
    for (int i = 0; i < 3; ++i) {
      const double sign = mirror_.angle_sign(i);
      angles[i] = sign * (s[rot[i]].value + (i == 2 ? fluoroscope_rotation_rad_ : 0.0));
      rates[i] = sign * s[rot[i]].d_dt;
      accelerations[i] = sign * s[rot[i]].d2_dt2;
    }
    const kane::RotationMotion<double> tibia_in_n =
        kane::rotation_motion(kane::RotationSequence::SpaceXYZ, angles, rates, accelerations);
    const Matrix3d& r_tib = tibia_in_n.rotation;
    const Vector3d& w_tib = tibia_in_n.angular_velocity;
    const Vector3d& alpha_tib = tibia_in_n.angular_acceleration;

    // Femur on tibia: body-fixed 3-2-1 (-flexion, b2, b1), Tib components.
    const kane::Vector3 rel_angles(-s.flexion.value,
                                   mirror_.angle_sign(1) * s[Channel::FemurRot2].value,
                                   mirror_.angle_sign(0) * s[Channel::FemurRot1].value);
    const kane::Vector3 rel_rates(-s.flexion.d_dt,
                                  mirror_.angle_sign(1) * s[Channel::FemurRot2].d_dt,
                                  mirror_.angle_sign(0) * s[Channel::FemurRot1].d_dt);
    const kane::Vector3 rel_acc(-s.flexion.d2_dt2,
                                mirror_.angle_sign(1) * s[Channel::FemurRot2].d2_dt2,
                                mirror_.angle_sign(0) * s[Channel::FemurRot1].d2_dt2);
    const kane::RotationMotion<double> femur_on_tibia =
        kane::rotation_motion(kane::RotationSequence::BodyZYX, rel_angles, rel_rates, rel_acc);
    const Matrix3d& r_rel = femur_on_tibia.rotation;
    const Vector3d& w_rel = femur_on_tibia.angular_velocity;
    const Vector3d& alpha_rel = femur_on_tibia.angular_acceleration;
    const Matrix3d r_fem = r_tib * r_rel;
    const Vector3d w_rel_n = r_tib * w_rel;
    const Vector3d w_fem = w_tib + w_rel_n;
    const Vector3d alpha_fem = alpha_tib + r_tib * alpha_rel + w_tib.cross(w_rel_n);

    // Tibia: every point turns about the pivot (N's origin).
    const Vector3d g_tib = r_tib * (-pivot_from_g_);
    tib.rotation = r_tib;
    tib.angular_velocity = w_tib;
    tib.angular_acceleration = alpha_tib;
    tib.position = g_tib;
    tib.velocity = w_tib.cross(g_tib);
    tib.acceleration = rigid_acceleration(w_tib, alpha_tib, g_tib);

    // Femoral centroid = tibial centroid + R_Tib * pos (pos in Tib components, mirrored).
    const Channel pos[3] = {Channel::FemurPosX, Channel::FemurPosY, Channel::FemurPosZ};
    Vector3d d_tib, d_tib_dot, d_tib_ddot;
    for (int i = 0; i < 3; ++i) {
      const double sign = mirror_.component_sign(i);
      d_tib[i] = sign * s[pos[i]].value;
      d_tib_dot[i] = sign * s[pos[i]].d_dt;
      d_tib_ddot[i] = sign * s[pos[i]].d2_dt2;
    }
    const Vector3d c_tib = r_tib * tibial_centroid_from_pivot_;
    const Vector3d d = r_tib * d_tib;
    const Vector3d d_dot = r_tib * d_tib_dot;
    const Vector3d d_ddot = r_tib * d_tib_ddot;
    const Vector3d c_fem = c_tib + d;
    const Vector3d c_fem_v = w_tib.cross(c_tib) + w_tib.cross(d) + d_dot;
    const Vector3d c_fem_a = rigid_acceleration(w_tib, alpha_tib, c_tib) +
                             rigid_acceleration(w_tib, alpha_tib, d) + 2.0 * w_tib.cross(d_dot) +
                             d_ddot;
    const Vector3d g_from_centroid = r_fem * (-femoral_centroid_from_g_);
    fem.rotation = r_fem;
    fem.angular_velocity = w_fem;
    fem.angular_acceleration = alpha_fem;
    fem.position = c_fem + g_from_centroid;
    fem.velocity = c_fem_v + w_fem.cross(g_from_centroid);
    fem.acceleration = c_fem_a + rigid_acceleration(w_fem, alpha_fem, g_from_centroid);
  }

  kin::FittedKinematics kinematics_;
  Mirror mirror_;
  double fluoroscope_rotation_rad_;
  kane::BodyId tibia_, femur_;
  Vector3d pivot_from_g_, tibial_centroid_from_pivot_, femoral_centroid_from_g_;
  int flexion_ = -1, medial_ap_ = -1, lateral_ap_ = -1, ligament_angle_ = -1, tilt_ = -1;
  int medial_ml_ = -1, lateral_ml_ = -1;
};

class MeanContact : public model::FrameElement {
 public:
  MeanContact(const YamlNode& spec, model::Builder& b) {
    point_ = b.point(spec.child("point"));
    const kane::BodyId body = b.model().kane.point(point_).body;
    if (body == kane::kGround) spec.child("point").fail("the contact point must be on the tibia");
    plateau_from_g_ =
        b.vector3(spec.child("plateau_midpoint_m")) - b.from_origin_to_mass_centre(body);
    ml_m_ = b.number(spec.child("ml_m"));
    medial_ap_ = b.required_quantity(spec, "contact_medial_ap");
    lateral_ap_ = b.required_quantity(spec, "contact_lateral_ap");
    contact_ap_ = b.model().quantities.add("contact_ap", model::Dimension::Length);
  }

  bool before_solve(const model::Model& model, model::Data& data, double /*t*/) const override {
    const double ap = 0.5 * (data.quantity(medial_ap_) + data.quantity(lateral_ap_));
    data.quantity(contact_ap_) = ap;
    kane::set_point_position(model.kane, data.kane, point_,
                             plateau_from_g_ + Vector3d(-ap, 0.0, ml_m_));
    return true;
  }

 private:
  kane::PointId point_;
  Vector3d plateau_from_g_;
  double ml_m_ = 0.0;
  int medial_ap_ = -1, lateral_ap_ = -1, contact_ap_ = -1;
};

class Patella : public model::FrameElement {
 public:
  Patella(const YamlNode& spec, model::Builder& b) {
    patellar_ligament_ = b.unknown(spec.child("patellar_ligament"));
    ligament_load_ = b.model().kane.unknown_load(patellar_ligament_);
    quadriceps_ = b.load(spec.child("quadriceps"));
    pf_normal_ = b.load(spec.child("patellofemoral_normal"));
    pf_ml_ = b.load(spec.child("patellofemoral_ml"));
    for (const kane::LoadId load : {quadriceps_, pf_normal_, pf_ml_})
      if (b.model().kane.load(load).magnitude != kane::Magnitude::Dependent)
        spec.fail("quadriceps and the patellofemoral loads must be dependent_loads");
    tibia_ = b.model().kane.load(ligament_load_).on;
    femur_ = b.model().kane.load(quadriceps_).on;
    midpoint_ = b.point(spec.child("patella_midpoint"));
    if (b.model().kane.point(midpoint_).body != tibia_)
      spec.child("patella_midpoint").fail("must be a point of the tibia");
    tuberosity_from_g_ =
        b.vector3(spec.child("tibial_tuberosity_m")) - b.from_origin_to_mass_centre(tibia_);
    ligament_length_m_ = b.positive(spec.child("ligament_length_m"));
    patella_length_m_ = b.positive(spec.child("patella_length_m"));
    const YamlNode angle_node = spec.child("quadriceps_angle_deg");
    const YamlNode angle = b.is_reference(angle_node) ? b.reference(angle_node) : angle_node;
    angle_at_t0_deg_ = angle.number("at_t0");
    angle_per_t_deg_ = angle.number("per_unit_t");
    ligament_angle_ = b.required_quantity(spec, "patellar_ligament_angle");
    tilt_ = b.required_quantity(spec, "patella_tilt");
    pl_to_quadriceps_ =
        b.model().quantities.add("patella.pl_to_quadriceps", model::Dimension::None);
    pfn_to_quadriceps_ =
        b.model().quantities.add("patella.pfn_to_quadriceps", model::Dimension::None);
  }

  bool before_solve(const model::Model& model, model::Data& data, double t) const override {
    const kane::Model& k = model.kane;
    kane::Data& kd = data.kane;
    PatellaGeometry geometry;
    patella_directions(data.quantity(ligament_angle_), data.quantity(tilt_), geometry);
    const double theta_q = (angle_at_t0_deg_ + angle_per_t_deg_ * t) * M_PI / 180.0;
    const Vector3d q_fem(std::sin(theta_q), std::cos(theta_q), 0.0);
    // Femur on tibia from the two bodies' orientations: R_TibFem = R_NTib^T R_NFem.
    const Matrix3d femur_on_tibia =
        kd.motion[static_cast<std::size_t>(tibia_.index)].rotation.transpose() *
        kd.motion[static_cast<std::size_t>(femur_.index)].rotation;
    geometry.quadriceps_direction = femur_on_tibia * q_fem;
    PatellaCoefficients c;
    if (!patella_coefficients(geometry, c)) {
      data.status.model_message =
          "patella statics singular: the quadriceps line is perpendicular to the patella "
          "(|q . p| < 1e-6), so no quadriceps force balances the patellar ligament";
      return false;
    }
    const Vector3d apex = tuberosity_from_g_ + ligament_length_m_ * geometry.ligament_direction;
    kane::set_point_position(k, kd, midpoint_, apex + 0.5 * patella_length_m_ * geometry.axis);
    kane::set_load_direction(k, kd, ligament_load_, geometry.ligament_direction, tibia_);
    kane::set_load_direction(k, kd, quadriceps_, -q_fem, femur_);
    kane::set_dependent_load(k, kd, quadriceps_, 0.0);
    kane::set_dependent_coefficient(k, kd, quadriceps_, patellar_ligament_, c.quadriceps);
    // On the femur: minus the femur-on-patella force.
    kane::set_load_direction(k, kd, pf_normal_, -geometry.anterior_normal, tibia_);
    kane::set_dependent_load(k, kd, pf_normal_, 0.0);
    kane::set_dependent_coefficient(k, kd, pf_normal_, patellar_ligament_, c.pf_normal);
    kane::set_load_direction(k, kd, pf_ml_, -Vector3d::UnitZ(), tibia_);
    kane::set_dependent_load(k, kd, pf_ml_, 0.0);
    kane::set_dependent_coefficient(k, kd, pf_ml_, patellar_ligament_, c.pf_ml);
    data.quantity(pl_to_quadriceps_) = 1.0 / c.quadriceps;
    data.quantity(pfn_to_quadriceps_) = c.pf_normal / c.quadriceps;
    return true;
  }

 private:
  kane::UnknownId patellar_ligament_;
  kane::LoadId ligament_load_, quadriceps_, pf_normal_, pf_ml_;
  kane::BodyId tibia_, femur_;
  kane::PointId midpoint_;
  Vector3d tuberosity_from_g_;
  double ligament_length_m_ = 0.0, patella_length_m_ = 0.0;
  double angle_at_t0_deg_ = 0.0, angle_per_t_deg_ = 0.0;
  int ligament_angle_ = -1, tilt_ = -1, pl_to_quadriceps_ = -1, pfn_to_quadriceps_ = -1;
};

}  // namespace

void register_knee_elements(model::ElementRegistry& registry, const RegistrationContext& context) {
  register_compartment_element(registry);
  registry.add("outten_registration", [context](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<RegistrationMotion>(spec, b, context);
  });
  registry.add("outten_contact", [](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<MeanContact>(spec, b);
  });
  registry.add("outten_patella", [](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<Patella>(spec, b);
  });
}

}  // namespace jointload::lowerlimb
