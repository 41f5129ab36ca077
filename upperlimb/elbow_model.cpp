#include "upperlimb/elbow_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/error.hpp"
#include "dynamics/force_elements.hpp"
#include "dynamics/mesh_contact_element.hpp"
#include "forces/contact_law.hpp"
#include "forces/ligament_law.hpp"
#include "forces/spring.hpp"
#include "forces/triangle_mesh.hpp"

namespace jointload::upperlimb {

using dynamics::Joint;
using dynamics::JointKind;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using kane::BodyId;
using kane::kGround;

std::string ElbowVariant::label() const {
  return std::string(wrapping ? "wrapping" : "no wrapping") + ", " +
         (toe_region ? "toe region" : "linear ligaments");
}

Vector3d body_xyz_angles(const Matrix3d& r) {
  const double q2 = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  return Vector3d(std::atan2(-r(1, 2), r(2, 2)), q2, std::atan2(-r(0, 1), r(0, 0)));
}

namespace {

constexpr double kTokenMass = 0.01;     // rams and the universal joint's cross [kg]
constexpr double kTokenInertia = 1e-6;  // [kg m^2]

Matrix3d rotation_z(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
}

forces::ContactLaw contact_law(const ContactLawData& d) {
  return forces::adams_impact_law(d.stiffness_N_per_mm_n, d.exponent, d.max_damping_N_s_per_mm,
                                  d.full_damping_depth_mm);
}

// A surface mesh from an STL in the bone's anatomical frame (mm), in the engine's body frame (at
// the mass centre G), moved into its material by `inset` along its vertex normals (the bone
// surface under a cartilage layer; elbow_description.hpp).
forces::TriangleMesh engine_mesh(const std::string& file, const Vector3d& mass_centre,
                                 double inset) {
  const forces::TriangleMesh read = forces::read_stl(file, 1e-3);
  std::vector<Vector3d> vertices(read.vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = read.vertices[i] - mass_centre - inset * read.vertex_normals[i].normalized();
  return forces::make_mesh(std::move(vertices), read.triangles,
                           inset > 0.0 ? file + " (moved in by the cartilage thickness)" : file);
}

// The pose (N) of each bone at the start and the bone's engine frame (at G).
struct StartPose {
  Matrix3d rotation;
  Vector3d origin;  // anatomical origin in N
  forces::RigidPose<double> engine(const BoneData& bone) const {
    forces::RigidPose<double> p;
    p.rotation = rotation;
    p.translation = origin + rotation * bone.mass_centre;
    return p;
  }
};

}  // namespace

ElbowModel build_elbow_model(const ElbowDescription& d, int specimen, const ElbowVariant& variant) {
  if (specimen < 1 || specimen > 3)
    throw InputError("elbow: --specimen must be 1, 2 or 3 (got " + std::to_string(specimen) + ")");
  const SpecimenData& sp = d.specimens[specimen - 1];
  ElbowModel out;
  out.specimen = specimen;
  out.variant = variant;
  out.initial_flexion = sp.initial_flexion;
  out.flexion_min = sp.flexion_min;
  out.flexion_max = sp.flexion_max;
  out.period_s = 1.0 / d.frequency_Hz;
  out.settle_s = d.settle_s;
  out.time_step_s = d.time_step_s;

  // Start posture in the humerus frame H: ulna and radius turned by the initial flexion about H's
  // Z axis (through H's origin, the capitellum centre), their origins at H's origin and the
  // description's origins (the ulna's sigmoid-notch centre sits on the flexion axis).
  const Matrix3d r_hf = rotation_z(sp.initial_flexion);
  const Vector3d ulna_origin_h = r_hf * d.ulna_origin_at_extension;
  const Vector3d radius_origin_h = r_hf * d.radius_origin_at_extension;
  const Vector3d hinge_h = d.humerus_hinge;
  const Vector3d joint_h = ulna_origin_h + r_hf * d.ulna_universal_joint;
  const Vector3d up = (hinge_h - joint_h).normalized();
  Vector3d across = Vector3d::UnitZ() - Vector3d::UnitZ().dot(up) * up;
  if (!(across.norm() > 1e-6))
    throw InputError(d.source + ": tester: the flexion axis is vertical at the start");
  across.normalize();
  Matrix3d r_hn;  // columns: ground axes in H components
  r_hn.col(0) = up.cross(across);
  r_hn.col(1) = up;
  r_hn.col(2) = across;
  const Matrix3d r_nh = r_hn.transpose();
  const auto to_ground = [&](const Vector3d& h) -> Vector3d { return r_nh * (h - joint_h); };
  StartPose humerus{r_nh, to_ground(Vector3d::Zero())};
  StartPose ulna{r_nh * r_hf, to_ground(ulna_origin_h)};
  StartPose radius{r_nh * r_hf, to_ground(radius_origin_h)};

  dynamics::ForwardModel& m = out.model;
  const auto inertia = [](const BoneData& b) -> Matrix3d {
    return b.principal_inertia.asDiagonal();
  };
  const Matrix3d token = Matrix3d::Identity() * kTokenInertia;
  const BodyId top_ram = m.add_body("top ram", kTokenMass, token);
  out.humerus = m.add_body("humerus", d.humerus.mass_kg, inertia(d.humerus));
  const BodyId bottom_ram = m.add_body("bottom ram", kTokenMass, token);
  const BodyId cross = m.add_body("universal joint cross", kTokenMass, token);
  out.ulna = m.add_body("ulna", d.ulna.mass_kg, inertia(d.ulna));
  out.radius = m.add_body("radius", d.radius.mass_kg, inertia(d.radius));
  out.humerus_origin = -d.humerus.mass_centre;
  out.ulna_origin = -d.ulna.mass_centre;
  out.radius_origin = -d.radius.mass_centre;

  Joint j;
  j.name = "top ram";
  j.kind = JointKind::Prismatic;
  j.child = top_ram;
  j.parent_offset = to_ground(hinge_h);
  j.axis = Vector3d::UnitY();
  m.add_joint(j);
  j = Joint{};
  j.name = "top hinge";
  j.kind = JointKind::Revolute;
  j.parent = top_ram;
  j.child = out.humerus;
  j.parent_orientation = r_nh;
  j.axis = across;  // ground z (horizontal, along the flexion axis) in humerus axes
  j.child_offset = hinge_h - d.humerus.mass_centre;
  m.add_joint(j);
  j = Joint{};
  j.name = "bottom ram";
  j.kind = JointKind::Revolute;
  j.child = bottom_ram;
  j.axis = Vector3d::UnitY();
  m.add_joint(j);
  j = Joint{};
  j.name = "universal joint, first axis";
  j.kind = JointKind::Revolute;
  j.parent = bottom_ram;
  j.child = cross;
  j.axis = Vector3d::UnitZ();
  m.add_joint(j);
  j = Joint{};
  j.name = "universal joint, second axis";
  j.kind = JointKind::Revolute;
  j.parent = cross;
  j.child = out.ulna;
  j.parent_orientation = ulna.rotation;
  j.axis = ulna.rotation.transpose() * Vector3d::UnitX();
  j.child_offset = d.ulna_universal_joint - d.ulna.mass_centre;
  m.add_joint(j);
  j = Joint{};
  j.name = "radius (free)";
  j.kind = JointKind::Free;
  j.child = out.radius;
  j.parent_offset = radius.engine(d.radius).translation;
  j.parent_orientation = radius.rotation;
  j.sequence = kane::RotationSequence::BodyXYZ;
  m.add_joint(j);
  m.set_gravity(Vector3d(0.0, -d.gravity, 0.0));

  // Drives.
  const double amplitude = d.ram_amplitude, twist = d.rotation_amplitude;
  const double omega = 2.0 * M_PI * d.frequency_Hz, ramp = d.ramp_fraction / d.frequency_Hz;
  const double settle = d.settle_s;
  const auto profile = [omega, ramp, settle](double t, double scale) {
    const double tau = t - settle;
    if (tau <= 0.0) return std::array<double, 3>{0.0, 0.0, 0.0};
    double h = 1.0, hd = 0.0, hdd = 0.0;
    if (tau < ramp) {
      const double x = tau / ramp;
      h = x * x * (3.0 - 2.0 * x);
      hd = 6.0 * x * (1.0 - x) / ramp;
      hdd = (6.0 - 12.0 * x) / (ramp * ramp);
    }
    const double s = std::sin(omega * tau), c = std::cos(omega * tau);
    return std::array<double, 3>{scale * h * s, scale * (hd * s + h * omega * c),
                                 scale * (hdd * s + 2.0 * hd * omega * c - h * omega * omega * s)};
  };
  dynamics::Constraint drive;
  drive.name = "top ram drive";
  drive.kind = dynamics::ConstraintKind::CoordinateDrive;
  drive.coordinate = kRamCoordinate;
  drive.drive = [profile, amplitude](double t) { return profile(t, -amplitude); };
  m.add_constraint(drive);
  drive.name = "bottom ram drive";
  drive.coordinate = kRotationCoordinate;
  drive.drive = [profile, twist](double t) { return profile(t, twist); };
  m.add_constraint(drive);

  // Bodies by bone; poses at the start for placing bundles.
  const auto body_of = [&](ElbowBody b) {
    return b == ElbowBody::kHumerus ? out.humerus : b == ElbowBody::kUlna ? out.ulna : out.radius;
  };
  const auto bone_of = [&](ElbowBody b) -> const BoneData& {
    return b == ElbowBody::kHumerus ? d.humerus : b == ElbowBody::kUlna ? d.ulna : d.radius;
  };
  const auto start_of = [&](ElbowBody b) -> const StartPose& {
    return b == ElbowBody::kHumerus ? humerus : b == ElbowBody::kUlna ? ulna : radius;
  };
  const auto engine_point = [&](ElbowBody b, const Vector3d& p) -> Vector3d {
    return p - bone_of(b).mass_centre;
  };
  const auto world_point = [&](ElbowBody b, const Vector3d& p) -> Vector3d {
    return start_of(b).rotation * p + start_of(b).origin;
  };

  // Contacts: cartilage surfaces and the bone under them.
  for (const Articulation& a : d.articulations) {
    for (bool bone : {false, true}) {
      const double inset = bone ? d.cartilage_thickness : 0.0;
      const forces::SphereSurface ball{engine_point(a.ball_body, a.ball_centre),
                                       a.ball_radius - inset, forces::Side::kSolid};
      if (!(ball.radius > 0.0))
        throw InputError(d.source + ": contact.articulations." + a.name +
                         ": ball radius not larger than the cartilage thickness");
      const double cavity_radius = a.ball_radius + a.clearance + inset;
      forces::Surface cavity;
      if (a.cavity_shape == CavityShape::kBore)
        cavity = forces::CylinderSurface{engine_point(a.cavity_body, a.cavity_centre), a.bore_axis,
                                         cavity_radius, forces::Side::kCavity};
      else
        cavity = forces::SphereSurface{engine_point(a.cavity_body, a.cavity_centre), cavity_radius,
                                       forces::Side::kCavity};
      const std::string name = a.name + (bone ? " (bone)" : " (cartilage)");
      const forces::ContactLaw law = contact_law(bone ? d.bone_law : d.cartilage_law);
      const BodyId ball_body = body_of(a.ball_body), cavity_body = body_of(a.cavity_body);
      const auto mesh = [&](const std::string& file, ElbowBody b) {
        return std::make_shared<const forces::MeshCollisionModel>(
            engine_mesh(file, bone_of(b).mass_centre, inset));
      };
      const bool ball_mesh = !a.ball_mesh_file.empty();
      const bool cavity_mesh = a.cavity_shape == CavityShape::kMesh;
      if (ball_mesh && cavity_mesh)
        m.add_force_element(std::make_shared<dynamics::MeshContactElement>(
            name, std::vector<BodyId>{ball_body, cavity_body}, mesh(a.ball_mesh_file, a.ball_body),
            mesh(a.cavity_mesh_file, a.cavity_body), law));
      else if (ball_mesh)
        m.add_force_element(std::make_shared<dynamics::MeshContactElement>(
            name, std::vector<BodyId>{ball_body, cavity_body}, mesh(a.ball_mesh_file, a.ball_body),
            cavity, law));
      else if (a.cavity_shape == CavityShape::kPolynomial) {
        // The bone under the cartilage: the field moved into the bone along its height axis.
        forces::PolynomialSurface patch = a.cavity_polynomial;
        patch.a[0][0] -= patch.outward * inset;
        patch = forces::moved_surface(patch, -bone_of(a.cavity_body).mass_centre);  // engine frame
        m.add_force_element(std::make_shared<dynamics::ContactElement>(
            name, std::vector<BodyId>{cavity_body, ball_body},
            forces::make_contact_pair(patch, ball, name), law));
      } else if (cavity_mesh)
        m.add_force_element(std::make_shared<dynamics::MeshContactElement>(
            name, std::vector<BodyId>{cavity_body, ball_body},
            mesh(a.cavity_mesh_file, a.cavity_body), forces::Surface(ball), law));
      else
        m.add_force_element(std::make_shared<dynamics::ContactElement>(
            name, std::vector<BodyId>{ball_body, cavity_body},
            forces::make_contact_pair(ball, cavity, name), law));
      out.elements.push_back(
          {name, bone ? ElementRole::kBoneContact : ElementRole::kCartilageContact, 0.0});
    }
  }

  // Ligaments.
  const double toe = variant.toe_region ? d.toe_strain : d.linear_variant_toe_strain;
  for (const LigamentData& l : d.ligaments) {
    const Vector3d p = world_point(l.origin_body, l.origin);
    Vector3d insertion = l.insertion;
    dynamics::BundleGeometry g;
    g.origin = engine_point(l.origin_body, l.origin);
    std::vector<BodyId> bodies{body_of(l.origin_body), body_of(l.insertion_body)};
    const bool wraps = variant.wrapping && l.wrap.has_value();
    if (wraps) {
      if (l.wrap->shape == WrapShape::kEllipsoid) {
        forces::WrapEllipsoid e;
        e.center = engine_point(l.wrap->body, l.wrap->point);
        e.radii = l.wrap->radii;
        g.obstacle = e;
      } else {
        forces::WrapCylinder c;
        c.point = engine_point(l.wrap->body, l.wrap->point);
        c.axis = l.wrap->axis;
        c.radius = l.wrap->radius;
        c.direction = l.wrap->direction;
        g.obstacle = c;
      }
      g.obstacle_slot = 2;
      bodies.push_back(body_of(l.wrap->body));
    }
    double l0 = 0.0;
    if (l.zero_load_length) {
      l0 = (*l.zero_load_length)[specimen - 1];
      const Vector3d anatomical = world_point(l.insertion_body, l.insertion);
      const Vector3d placed =
          p + l0 * (1.0 + d.ligament_reference_strain) * (anatomical - p).normalized();
      insertion = start_of(l.insertion_body).rotation.transpose() *
                  (placed - start_of(l.insertion_body).origin);
    }
    g.insertion = engine_point(l.insertion_body, insertion);
    if (!l.zero_load_length) {
      forces::EllipsoidWrapData unused;
      const forces::WrapPath<double> path =
          dynamics::bundle_path(g, unused, start_of(l.origin_body).engine(bone_of(l.origin_body)),
                                start_of(l.insertion_body).engine(bone_of(l.insertion_body)),
                                wraps ? start_of(l.wrap->body).engine(bone_of(l.wrap->body))
                                      : start_of(l.origin_body).engine(bone_of(l.origin_body)),
                                l.name);
      l0 = path.length / (1.0 + d.ligament_reference_strain);
    }
    forces::LigamentLaw law =
        forces::blankevoort_law(l.alpha_N_per_m, l0, toe, d.ligament_damping_N_s_per_m);
    law.damping_ramp_strain = d.damping_ramp_strain;
    if (wraps)
      m.add_force_element(std::make_shared<dynamics::BundleElement<3>>(l.name, bodies, law, g));
    else
      m.add_force_element(std::make_shared<dynamics::BundleElement<2>>(l.name, bodies, law, g));
    out.elements.push_back({l.name, ElementRole::kLigament, l0});
  }

  // Linear springs (IOM, DRUJ) and the triceps.
  const auto add_spring = [&](const SpringData& s, double initial_tension, ElementRole role) {
    const double length = (world_point(s.b_body, s.b) - world_point(s.a_body, s.a)).norm();
    const double free_length = length - initial_tension / s.stiffness_N_per_m;
    if (!(free_length > 0.0))
      throw InputError(d.source + ": " + s.name + ": initial tension longer than the spring");
    // Rahman: "a damping coefficient of 0.5 Ns/mm was included in each spring element". A
    // tension-only linear spring is the Blankevoort law without toe region (alpha = k): used so
    // that the damping onset ramp applies to these springs too.
    forces::LigamentLaw law = forces::blankevoort_law(s.stiffness_N_per_m, free_length, 0.0,
                                                      d.ligament_damping_N_s_per_m);
    law.damping_ramp_strain = d.damping_ramp_strain;
    dynamics::BundleGeometry g;
    g.origin = engine_point(s.a_body, s.a);
    g.insertion = engine_point(s.b_body, s.b);
    m.add_force_element(std::make_shared<dynamics::BundleElement<2>>(
        s.name, std::vector<BodyId>{body_of(s.a_body), body_of(s.b_body)}, law, g));
    out.elements.push_back({s.name, role, free_length});
    return free_length;
  };
  for (const SpringData& s : d.springs)
    for (int k : s.specimens)
      if (k == specimen) add_spring(s, 0.0, ElementRole::kSpring);
  out.triceps_free_length_m =
      add_spring(d.triceps, d.triceps_initial_tension_N, ElementRole::kTriceps);
  return out;
}

}  // namespace jointload::upperlimb
