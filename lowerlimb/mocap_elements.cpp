#include "lowerlimb/mocap_elements.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/output.hpp"
#include "lowerlimb/compartment_split.hpp"
#include "lowerlimb/flexor_lines.hpp"
#include "lowerlimb/patella.hpp"
#include "lowerlimb/patellar_curves.hpp"

namespace jointload::lowerlimb {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const MocapFrame* find_frame(const MocapTrialData& trial, double t) {
  const auto it =
      std::lower_bound(trial.frames.begin(), trial.frames.end(), t,
                       [](const MocapFrame& f, double time) { return f.time_s < time; });
  if (it == trial.frames.end() || it->time_s != t) return nullptr;
  return &*it;
}

const kane::BodyMotion& motion_of(const model::Data& data, kane::BodyId body) {
  return data.kane.motion[static_cast<std::size_t>(body.index)];
}

// A lab point as the body-fixed position kane keeps (from the mass centre, body axes).
Vector3d body_position(const kane::BodyMotion& m, const Vector3d& lab) {
  return m.rotation.transpose() * (lab - m.position);
}

class MocapMotion : public model::FrameElement {
 public:
  MocapMotion(const YamlNode& spec, model::Builder& b, const MocapContext& context)
      : trial_(context.trial) {
    tibia_ = b.body(spec.child("tibia"));
    femur_ = b.body(spec.child("femur"));
    tibia_g_ = b.from_origin_to_mass_centre(tibia_);
    femur_g_ = b.from_origin_to_mass_centre(femur_);
    const model::InputQuantity& force = b.provide_input(spec.child("ground_force"));
    const model::InputQuantity& moment = b.provide_input(spec.child("ground_moment"));
    if (force.frame != kane::kGround || moment.frame != kane::kGround)
      spec.fail("the ground reaction inputs must be in ground (lab) axes");
    force_ = force.first_slot;
    moment_ = moment.first_slot;
    model::QuantityLayout& q = b.model().quantities;
    for (const char* name : {"flexion", "knee_adduction", "knee_internal_rotation", "hip_flexion",
                             "hip_adduction", "hip_internal_rotation"})
      angles_.push_back(q.add(name, model::Dimension::Angle));
    loaded_ = q.add("foot_loaded", model::Dimension::None);
  }

  bool before_solve(const model::Model& model, model::Data& data, double t) const override {
    const MocapFrame* f = find_frame(*trial_, t);
    if (!f) {
      data.status.model_message = "t = " + format_number(t) + " s is not an analysed frame";
      return false;
    }
    kane::set_body_motion(model.kane, data.kane, tibia_, body_motion(f->tibia, tibia_g_));
    kane::set_body_motion(model.kane, data.kane, femur_, body_motion(f->femur, femur_g_));
    for (int i = 0; i < 3; ++i) {
      data.quantity(force_ + i) = f->ground_force_N[i];
      data.quantity(moment_ + i) = f->ground_moment_Nm[i];
    }
    const double angles[6] = {f->knee.flexion, f->knee.adduction, f->knee.internal_rotation,
                              f->hip.flexion,  f->hip.adduction,  f->hip.internal_rotation};
    for (int i = 0; i < 6; ++i) data.quantity(angles_[static_cast<std::size_t>(i)]) = angles[i];
    data.quantity(loaded_) = f->loaded ? 1.0 : 0.0;
    return true;
  }

 private:
  // The mass centre's motion from the origin's: G = O + R g.
  static kane::BodyMotion body_motion(const OriginMotion& o, const Vector3d& g_from_origin) {
    kane::BodyMotion m;
    const Vector3d u = o.pose.rotation * g_from_origin;
    const Vector3d& w = o.angular_velocity;
    m.rotation = o.pose.rotation;
    m.angular_velocity = w;
    m.angular_acceleration = o.angular_acceleration;
    m.position = o.pose.translation + u;
    m.velocity = o.velocity + w.cross(u);
    m.acceleration = o.acceleration + o.angular_acceleration.cross(u) + w.cross(w.cross(u));
    return m;
  }

  std::shared_ptr<const MocapTrialData> trial_;
  kane::BodyId tibia_, femur_;
  Vector3d tibia_g_, femur_g_;
  int force_ = -1, moment_ = -1, loaded_ = -1;
  std::vector<int> angles_;
};

enum class FlexorChoice { Morrison, Hamstrings, Gastrocnemius };
enum MuscleGroup { kQuadriceps = 1, kHamstrings = 2, kGastrocnemius = 3 };

class MorrisonReduction : public model::FrameElement {
 public:
  MorrisonReduction(const YamlNode& spec, model::Builder& b, const MocapContext& context)
      : trial_(context.trial) {
    const kane::Model& k = b.model().kane;
    muscle_ = b.unknown(spec.child("muscle"));
    muscle_load_ = k.unknown_load(muscle_);
    tibia_ = k.load(muscle_load_).on;
    quadriceps_ = b.load(spec.child("quadriceps"));
    pf_normal_ = b.load(spec.child("patellofemoral_normal"));
    pf_ml_ = b.load(spec.child("patellofemoral_ml"));
    femur_ = k.load(quadriceps_).on;
    const YamlNode tibial = spec.child("flexor_tibial"), femoral = spec.child("flexor_femoral");
    if (tibial.size() != 3) tibial.fail("expected three dependent loads on the tibia");
    if (femoral.size() != 2) femoral.fail("expected two dependent loads on the femur");
    for (std::size_t i = 0; i < 3; ++i) flexor_tibial_[i] = b.load(tibial.at(i));
    for (std::size_t i = 0; i < 2; ++i) flexor_femoral_[i] = b.load(femoral.at(i));
    gas_tibial_ = b.load(spec.child("gastrocnemius_tibial"));
    const YamlNode gas_femoral = spec.child("gastrocnemius_femoral");
    if (gas_femoral.size() != 2) gas_femoral.fail("expected two dependent loads on the femur");
    for (std::size_t i = 0; i < 2; ++i) gas_femoral_[i] = b.load(gas_femoral.at(i));
    ankle_share_ = b.number(spec.child("gastrocnemius_ankle_share"));
    if (!(ankle_share_ >= 0.0 && ankle_share_ <= 1.0))
      spec.child("gastrocnemius_ankle_share").fail("must lie in [0, 1] (0 = off)");
    std::vector<kane::LoadId> dependent = {quadriceps_, pf_normal_, pf_ml_};
    for (const kane::LoadId l : flexor_tibial_) dependent.push_back(l);
    for (const kane::LoadId l : flexor_femoral_) dependent.push_back(l);
    dependent.push_back(gas_tibial_);
    for (const kane::LoadId l : gas_femoral_) dependent.push_back(l);
    for (const kane::LoadId l : dependent)
      if (k.load(l).magnitude != kane::Magnitude::Dependent)
        spec.fail("quadriceps, patellofemoral and flexor loads must be dependent_loads");
    for (const kane::LoadId l : flexor_tibial_)
      if (k.load(l).on != tibia_) tibial.fail("flexor_tibial loads must act on the tibia");
    for (const kane::LoadId l : flexor_femoral_)
      if (k.load(l).on != femur_) femoral.fail("flexor_femoral loads must act on the femur");
    midpoint_ = b.point(spec.child("patella_midpoint"));
    contact_ = b.point(spec.child("contact"));
    tibia_g_ = b.from_origin_to_mass_centre(tibia_);
    femur_g_ = b.from_origin_to_mass_centre(femur_);
    contact_from_origin_ = k.point(contact_).position + tibia_g_;
    tuberosity_ = b.vector3(spec.child("tibial_tuberosity_m"));
    quadriceps_origin_ = b.vector3(spec.child("quadriceps_origin_m"));
    ligament_length_m_ = b.positive(spec.child("ligament_length_m"));
    patella_length_m_ = b.positive(spec.child("patella_length_m"));
    const YamlNode forces_node = spec.child("max_isometric_force_N");
    const YamlNode forces = b.is_reference(forces_node) ? b.reference(forces_node) : forces_node;
    const char* keys[kFlexorMuscleCount] = {"semimembranosus",      "semitendinosus",
                                            "biceps_femoris_long",  "biceps_femoris_short",
                                            "gastrocnemius_medial", "gastrocnemius_lateral"};
    for (int i = 0; i < kFlexorMuscleCount; ++i) weight_[i] = forces.child(keys[i]).positive();
    const YamlNode flexors_node = spec.child("flexors");
    const YamlNode flexors =
        b.is_reference(flexors_node) ? b.reference(flexors_node) : flexors_node;
    choice_ = flexors.choice<FlexorChoice>({{"morrison", FlexorChoice::Morrison},
                                            {"hamstrings", FlexorChoice::Hamstrings},
                                            {"gastrocnemius", FlexorChoice::Gastrocnemius}});
    const kin::SegmentModel& s = trial_->segment_model;
    scale_ = flexor_scale(
        s.femur_length_m, s.tibia_length_m,
        std::abs(s.hip_in_pelvis.z()) > 0 ? std::abs(s.hip_in_pelvis.z()) : kGenericHipHalfWidthM);
    side_sign_ = trial_->side == kin::Side::Right ? 1.0 : -1.0;
    force_ = b.required_quantity(spec, "ground_force.1");
    moment_ = b.required_quantity(spec, "ground_moment.1");
    flexion_ = b.required_quantity(spec, "flexion");
    model::QuantityLayout& q = b.model().quantities;
    using model::Dimension;
    knee_moment_ = q.add("knee_extension_moment", Dimension::Torque);
    ankle_moment_ = q.add("ankle_plantarflexion_moment", Dimension::Torque);
    group_ = q.add("muscle_group", Dimension::None);
    patellar_ligament_ = q.add("patellar_ligament", Dimension::Force);
    hamstrings_ = q.add("hamstrings", Dimension::Force);
    gastrocnemius_ = q.add("gastrocnemius", Dimension::Force);
    gas_known_ = q.add("gastrocnemius_from_ankle", Dimension::Force);
    pl_to_q_ = q.add("patella.pl_to_quadriceps", Dimension::None);
    pfn_to_q_ = q.add("patella.pfn_to_quadriceps", Dimension::None);
    contact_ap_ = q.add("contact_ap", Dimension::Length);
    ground_[0] = q.add("ground_posterior", Dimension::Force);
    ground_[1] = q.add("ground_superior", Dimension::Force);
    ground_[2] = q.add("ground_lateral", Dimension::Force);
    if (const auto lateral = spec.optional("lateral"))
      for (const YamlNode& item : lateral->items()) {
        const int from = b.quantity(item);
        lateral_.push_back({from, q.add(item.text() + ".lateral", q.dimension(from))});
      }
  }

  bool before_solve(const model::Model& model, model::Data& data, double t) const override {
    const MocapFrame* f = find_frame(*trial_, t);
    if (!f) {
      data.status.model_message = "t = " + format_number(t) + " s is not an analysed frame";
      return false;
    }
    const kane::Model& k = model.kane;
    kane::Data& kd = data.kane;
    const kane::BodyMotion& tib = motion_of(data, tibia_);
    const kane::BodyMotion& fem = motion_of(data, femur_);
    const Vector3d z_tibia = tib.rotation.col(2);

    // Net moment of the thigh on the shank about the contact point (shank Newton-Euler).
    const kane::Body& body = k.body(tibia_);
    const Vector3d ground_force(data.quantity(force_), data.quantity(force_ + 1),
                                data.quantity(force_ + 2));
    const Vector3d ground_moment(data.quantity(moment_), data.quantity(moment_ + 1),
                                 data.quantity(moment_ + 2));
    const Matrix3d inertia = tib.rotation * body.central_inertia * tib.rotation.transpose();
    const Vector3d knee_force =
        body.mass * tib.acceleration - ground_force - body.mass * k.gravity();
    const Vector3d contact = tib.position + tib.rotation * (contact_from_origin_ - tibia_g_);
    const Vector3d moment_about_contact =
        inertia * tib.angular_acceleration +
        tib.angular_velocity.cross(inertia * tib.angular_velocity) - ground_moment -
        (contact - tib.position).cross(knee_force) -
        (f->ankle_centre - tib.position).cross(ground_force);
    const double extension_moment = moment_about_contact.dot(z_tibia);
    const double plantarflexion = ground_moment.dot(z_tibia);
    data.quantity(knee_moment_) = extension_moment;
    data.quantity(ankle_moment_) = plantarflexion;
    data.quantity(contact_ap_) = contact_from_origin_.x();

    // Ankle-share option: in stance with a plantarflexing ankle, the gastrocnemius carries its
    // share of the ankle moment (a known load); the rest of the knee moment picks the unknown.
    for (const kane::LoadId l : {gas_tibial_, gas_femoral_[0], gas_femoral_[1]}) {
      kane::set_load_direction(k, kd, l, Vector3d::UnitX(), kane::kGround);
      kane::set_dependent_load(k, kd, l, 0.0);
    }
    double remaining = extension_moment;
    data.quantity(gas_known_) = 0.0;
    if (ankle_share_ > 0.0 && f->loaded && plantarflexion > 0.0)
      remaining -= gastrocnemius_from_ankle(model, data, *f, plantarflexion, contact, tib);

    int group = kQuadriceps;
    if (remaining < 0.0) {
      group = choice_ == FlexorChoice::Hamstrings || ankle_share_ > 0.0 ? kHamstrings
              : choice_ == FlexorChoice::Gastrocnemius                  ? kGastrocnemius
              : (f->loaded && plantarflexion > 0.0)                     ? kGastrocnemius
                                                                        : kHamstrings;
    }
    data.quantity(group_) = group;

    // Every dependent load off, with some valid direction; the carrying group sets its own.
    for (const kane::LoadId l : {quadriceps_, pf_normal_, pf_ml_}) {
      kane::set_load_direction(k, kd, l, Vector3d::UnitX(), kane::kGround);
      kane::set_dependent_load(k, kd, l, 0.0);
    }
    for (const kane::LoadId l : flexor_tibial_) {
      kane::set_load_direction(k, kd, l, Vector3d::UnitX(), kane::kGround);
      kane::set_dependent_load(k, kd, l, 0.0);
    }
    for (const kane::LoadId l : flexor_femoral_) {
      kane::set_load_direction(k, kd, l, Vector3d::UnitX(), kane::kGround);
      kane::set_dependent_load(k, kd, l, 0.0);
    }
    data.quantity(pl_to_q_) = 0.0;
    data.quantity(pfn_to_q_) = 0.0;
    if (group == kQuadriceps) return extensors(model, data, tib, fem);
    flexors(model, data, *f, group, tib);
    return true;
  }

  void after_solve(const model::Model& model, model::Data& data) const override {
    const double m = data.quantity(model.unknown_slot[static_cast<std::size_t>(muscle_.index)]);
    const int group = static_cast<int>(data.quantity(group_));
    data.quantity(patellar_ligament_) = group == kQuadriceps ? m : 0.0;
    data.quantity(hamstrings_) = group == kHamstrings ? m * group_total(kHamstrings) : 0.0;
    data.quantity(gastrocnemius_) =
        data.quantity(gas_known_) +
        (group == kGastrocnemius ? m * group_total(kGastrocnemius) : 0.0);
    const kane::BodyMotion& tib = motion_of(data, tibia_);
    const Vector3d g(data.quantity(force_), data.quantity(force_ + 1), data.quantity(force_ + 2));
    const Vector3d local = tib.rotation.transpose() * g;
    data.quantity(ground_[0]) = -local.x();
    data.quantity(ground_[1]) = local.y();
    data.quantity(ground_[2]) = side_sign_ * local.z();
    for (const auto& [from, to] : lateral_) data.quantity(to) = side_sign_ * data.quantity(from);
  }

 private:
  // Group tension / the first (unknown) muscle's tension.
  double group_total(int group) const {
    if (group == kHamstrings)
      return (weight_[0] + weight_[1] + weight_[2] + weight_[3]) / weight_[0];
    return (weight_[4] + weight_[5]) / weight_[4];
  }

  // Sets the gastrocnemius (both heads, shared by maximum isometric force) to carry
  // ankle_share_ of the plantarflexing ankle moment; returns its moment on the shank about the
  // contact point along the tibia's z (+ extending).
  double gastrocnemius_from_ankle(const model::Model& model, model::Data& data, const MocapFrame& f,
                                  double plantarflexion, const Vector3d& contact,
                                  const kane::BodyMotion& tib) const {
    const kane::Model& k = model.kane;
    kane::Data& kd = data.kane;
    const kane::BodyMotion& fem = motion_of(data, femur_);
    const Vector3d z = tib.rotation.col(2);
    const double total = weight_[4] + weight_[5];
    Vector3d distal = Vector3d::Zero(), pull = Vector3d::Zero();  // per unit group tension
    std::array<Vector3d, 2> proximal{}, u{};
    double ankle_arm = 0.0;  // plantarflexing moment on the foot per unit group tension
    for (int i = 0; i < 2; ++i) {
      const KneeSpan span = knee_span(static_cast<FlexorMuscle>(4 + i), data.quantity(flexion_));
      proximal[i] = lab_point(f, span.proximal);
      distal = lab_point(f, span.distal);
      u[i] = (proximal[i] - distal).normalized();
      pull += weight_[4 + i] / total * u[i];
      // Plantarflexion on the foot is about -z (ISB: +z turns the toes up).
      ankle_arm -= weight_[4 + i] / total * ((distal - f.ankle_centre).cross(u[i])).dot(z);
    }
    if (!(ankle_arm > 1e-4)) return 0.0;  // no plantarflexing moment arm: leave it to Morrison
    const double tension = ankle_share_ * plantarflexion / ankle_arm;
    data.quantity(gas_known_) = tension;
    kane::set_point_position(k, kd, k.load(gas_tibial_).point, body_position(tib, distal));
    kane::set_load_direction(k, kd, gas_tibial_, pull, kane::kGround);
    kane::set_dependent_load(k, kd, gas_tibial_, tension * pull.norm());
    for (int i = 0; i < 2; ++i) {
      const kane::LoadId l = gas_femoral_[static_cast<std::size_t>(i)];
      kane::set_point_position(k, kd, k.load(l).point, body_position(fem, proximal[i]));
      kane::set_load_direction(k, kd, l, -u[i], kane::kGround);
      kane::set_dependent_load(k, kd, l, tension * weight_[4 + i] / total);
    }
    return tension * ((distal - contact).cross(pull)).dot(z);
  }

  bool extensors(const model::Model& model, model::Data& data, const kane::BodyMotion& tib,
                 const kane::BodyMotion& fem) const {
    const kane::Model& k = model.kane;
    kane::Data& kd = data.kane;
    const double flexion = data.quantity(flexion_);
    // Patella in ISB tibia axes (x anterior): the angles are + when the proximal end is anterior.
    const double pl = patellar_ligament_angle(flexion).value;
    const double tilt = patellar_tilt_angle(flexion).value;
    PatellaGeometry g;
    g.ligament_direction = Vector3d(std::sin(pl), std::cos(pl), 0.0);
    g.axis = Vector3d(std::sin(tilt), std::cos(tilt), 0.0);
    g.anterior_normal = Vector3d(std::cos(tilt), -std::sin(tilt), 0.0);
    const Vector3d apex = tuberosity_ + ligament_length_m_ * g.ligament_direction;
    const Vector3d base = apex + patella_length_m_ * g.axis;
    const Vector3d midpoint = apex + 0.5 * patella_length_m_ * g.axis;
    // Quadriceps: from the patellar base toward its origin on the femur (tibia axes).
    const Vector3d base_lab = tib.position + tib.rotation * (base - tibia_g_);
    const Vector3d origin_lab = fem.position + fem.rotation * (quadriceps_origin_ - femur_g_);
    g.quadriceps_direction = (tib.rotation.transpose() * (origin_lab - base_lab)).normalized();
    PatellaCoefficients c;
    if (!patella_coefficients(g, c)) {
      data.status.model_message =
          "patella statics singular: the quadriceps line is perpendicular to the patella";
      return false;
    }
    kane::set_point_position(k, kd, k.load(muscle_load_).point, tuberosity_ - tibia_g_);
    kane::set_load_direction(k, kd, muscle_load_, g.ligament_direction, tibia_);
    kane::set_point_position(k, kd, midpoint_, midpoint - tibia_g_);
    kane::set_load_direction(k, kd, quadriceps_, -g.quadriceps_direction, tibia_);
    kane::set_dependent_coefficient(k, kd, quadriceps_, muscle_, c.quadriceps);
    kane::set_load_direction(k, kd, pf_normal_, -g.anterior_normal, tibia_);
    kane::set_dependent_coefficient(k, kd, pf_normal_, muscle_, c.pf_normal);
    kane::set_load_direction(k, kd, pf_ml_, -Vector3d::UnitZ(), tibia_);
    kane::set_dependent_coefficient(k, kd, pf_ml_, muscle_, c.pf_ml);
    data.quantity(pl_to_q_) = 1.0 / c.quadriceps;
    data.quantity(pfn_to_q_) = c.pf_normal / c.quadriceps;
    return true;
  }

  Vector3d lab_point(const MocapFrame& f, const FlexorPathPoint& p) const {
    const Vector3d offset = subject_offset(p, scale_, trial_->side);
    switch (p.body) {
      case PathBody::Pelvis:
        return f.femur.pose.translation + f.pelvis.rotation * offset;
      case PathBody::Femur:
        return f.femur.pose.apply(offset);
      case PathBody::Tibia:
        return f.tibia.pose.apply(offset);
      case PathBody::Foot:
        break;
    }
    return f.foot.apply(offset);
  }

  void flexors(const model::Model& model, model::Data& data, const MocapFrame& f, int group,
               const kane::BodyMotion& tib) const {
    const kane::Model& k = model.kane;
    kane::Data& kd = data.kane;
    const double flexion = data.quantity(flexion_);
    const kane::BodyMotion& fem = motion_of(data, femur_);
    const int first = group == kHamstrings ? 0 : 4;
    const int count = group == kHamstrings ? 4 : 2;
    int tibial = 0, femoral = 0;
    for (int i = first; i < first + count; ++i) {
      const KneeSpan span = knee_span(static_cast<FlexorMuscle>(i), flexion);
      const Vector3d proximal = lab_point(f, span.proximal);
      const Vector3d distal = lab_point(f, span.distal);
      const Vector3d u = (proximal - distal).normalized();  // pull on the distal body
      const double share = weight_[i] / weight_[first];
      if (i == first) {
        kane::set_point_position(k, kd, k.load(muscle_load_).point, body_position(tib, distal));
        kane::set_load_direction(k, kd, muscle_load_, u, kane::kGround);
      } else {
        const kane::LoadId l = flexor_tibial_[static_cast<std::size_t>(tibial++)];
        kane::set_point_position(k, kd, k.load(l).point, body_position(tib, distal));
        kane::set_load_direction(k, kd, l, u, kane::kGround);
        kane::set_dependent_coefficient(k, kd, l, muscle_, share);
      }
      if (span.proximal.body == PathBody::Femur) {
        const kane::LoadId l = flexor_femoral_[static_cast<std::size_t>(femoral++)];
        kane::set_point_position(k, kd, k.load(l).point, body_position(fem, proximal));
        kane::set_load_direction(k, kd, l, -u, kane::kGround);
        kane::set_dependent_coefficient(k, kd, l, muscle_, share);
      }
    }
  }

  std::shared_ptr<const MocapTrialData> trial_;
  kane::UnknownId muscle_;
  kane::LoadId muscle_load_, quadriceps_, pf_normal_, pf_ml_;
  std::array<kane::LoadId, 3> flexor_tibial_{};
  std::array<kane::LoadId, 2> flexor_femoral_{};
  kane::LoadId gas_tibial_;
  std::array<kane::LoadId, 2> gas_femoral_{};
  double ankle_share_ = 0.0;
  int gas_known_ = -1;
  kane::BodyId tibia_, femur_;
  kane::PointId midpoint_, contact_;
  Vector3d tibia_g_, femur_g_, contact_from_origin_, tuberosity_, quadriceps_origin_;
  double ligament_length_m_ = 0.0, patella_length_m_ = 0.0;
  std::array<double, kFlexorMuscleCount> weight_{};
  FlexorChoice choice_ = FlexorChoice::Morrison;
  FlexorScale scale_;
  double side_sign_ = 1.0;
  int force_ = -1, moment_ = -1, flexion_ = -1;
  int knee_moment_ = -1, ankle_moment_ = -1, group_ = -1, patellar_ligament_ = -1, hamstrings_ = -1,
      gastrocnemius_ = -1, pl_to_q_ = -1, pfn_to_q_ = -1, contact_ap_ = -1;
  std::array<int, 3> ground_{};
  std::vector<std::pair<int, int>> lateral_;
};

}  // namespace

void register_mocap_elements(model::ElementRegistry& registry, const MocapContext& context) {
  register_compartment_element(registry);
  registry.add("mocap_motion", [context](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<MocapMotion>(spec, b, context);
  });
  registry.add("morrison_reduction", [context](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<MorrisonReduction>(spec, b, context);
  });
}

}  // namespace jointload::lowerlimb
