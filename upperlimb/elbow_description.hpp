#pragma once
// upperlimb::ElbowDescription — Rahman 2013's multibody elbow in the dynamic tester, as read from
// a model description (data/models/elbow_rahman2013.yaml; read_elbow_description).
//
// Frames (Rahman 2013 section 3.2, after Ferreira et al. 2011 and Morrey & Chao 1976), written
// once here. Humerus H: origin at the capitellum centre (sphere fit), +Z toward the trochlear
// sulcus centre (the flexion axis, medial), +X toward the humeral head (proximal), +Y = Z x X (for
// the left elbow the bundled file describes: posterior). Ulna U: origin at the centre of the
// greater sigmoid notch; radius R: origin at the radial head centre; both with H's axes at full
// extension. Joint rotations of U and R relative to H: body-fixed 1-2-3 (X-Y-Z) Cardan angles =
// internal-external rotation, adduction-abduction, flexion-extension (+ flexion about +Z).
// The file gives lengths in mm, angles in deg, stiffness per mm; this struct holds SI (m, rad, N/m)
// except where a name says otherwise.
//
// Tester (Rahman 3.1): the humerus hangs from the top ram by a 1-DOF hinge parallel to the flexion
// axis; the top ram moves vertically (a sinusoid of `ram_amplitude` each way); the ulna sits in a
// cup on a universal joint (first axis parallel to the flexion axis) on the bottom ram, which
// turns about the vertical (a sinusoid of `rotation_amplitude` at the same frequency); the radius
// is free. Vertical: the line from the humerus hinge to the universal joint at the start.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "forces/contact_geometry.hpp"

namespace jointload::upperlimb {

enum class ElbowBody { kHumerus, kUlna, kRadius };
const char* to_string(ElbowBody body);

struct BoneData {
  double mass_kg = 0.0;
  Eigen::Vector3d mass_centre = Eigen::Vector3d::Zero();        // body frame [m]
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // about G, body axes [kg m^2]
};

struct ContactLawData {
  double stiffness_N_per_mm_n = 0.0, exponent = 1.5;
  double max_damping_N_s_per_mm = 0.0, full_damping_depth_mm = 0.0;
};

// A ball (solid sphere) on one bone in a socket (spherical cavity) or bore (cylindrical cavity)
// on another: the cartilage surfaces; the bone surfaces under them are the same shapes offset by
// the cartilage thickness on each side (a bone-bone pair with the bone law). Either surface may
// instead be a triangle mesh (`shape: mesh`, `file:` an STL in the body frame, millimetres,
// relative to the model file's folder; contact through FCL, dynamics/mesh_contact_element.hpp):
// its bone surface is the mesh moved into its material along its vertex normals by the thickness.
// A mesh ball keeps its sphere fit (centre, radius), which sizes an analytic cavity. The cavity may
// also be a bivariate polynomial height field (`shape: polynomial`: Engin & Moeinzadeh 1982 eq. 1,
// forces/contact_geometry.hpp: `coefficients` in table order in `units` (cm, mm or m),
// `height_axis`, `u_axis`, `v_axis` (0, 1, 2 = body X, Y, Z), `outward` (+1: the bone lies at
// h < f), `height_offset_mm` added to f (its placement along the height axis) and an optional
// patch `u_range_mm`, `v_range_mm`); its bone surface is the field moved by the cartilage
// thickness along the height axis into the bone (a normal offset only where the patch is flat).
// The analytic shapes remain the default.
enum class CavityShape { kSphere, kBore, kMesh, kPolynomial };

struct Articulation {
  std::string name;
  ElbowBody ball_body = ElbowBody::kHumerus;
  Eigen::Vector3d ball_centre = Eigen::Vector3d::Zero();
  double ball_radius = 0.0;    // the ball's sphere fit
  std::string ball_mesh_file;  // non-empty: the ball's surface is this mesh
  ElbowBody cavity_body = ElbowBody::kUlna;
  CavityShape cavity_shape = CavityShape::kSphere;
  Eigen::Vector3d cavity_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d bore_axis = Eigen::Vector3d::UnitX();
  double clearance = 0.0;                       // cavity radius - ball radius (sphere, bore)
  std::string cavity_mesh_file;                 // kMesh
  forces::PolynomialSurface cavity_polynomial;  // kPolynomial, body frame (SI, offset applied)
};

// The obstacle a bundle wraps over (forces/wrapping.hpp), fixed on `body`: a cylinder
// (`wrap_cylinder`: point on the axis, axis, radius, direction) or an ellipsoid (`wrap_ellipsoid`:
// centre, principal radii along the body's X, Y, Z axes; the path wraps when the straight segment
// passes through it, round the side it passes nearest).
enum class WrapShape { kCylinder, kEllipsoid };

struct WrapData {
  ElbowBody body = ElbowBody::kRadius;
  WrapShape shape = WrapShape::kCylinder;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // cylinder: on the axis; ellipsoid: centre
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // cylinder
  double radius = 0.0;                              // cylinder
  int direction = 0;                                // cylinder
  Eigen::Vector3d radii = Eigen::Vector3d::Zero();  // ellipsoid
};

struct LigamentData {
  std::string name;
  ElbowBody origin_body = ElbowBody::kHumerus, insertion_body = ElbowBody::kUlna;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), insertion = Eigen::Vector3d::Zero();
  double alpha_N_per_m = 0.0;
  std::optional<std::array<double, 3>> zero_load_length;  // per specimen [m]; none: from geometry
  std::optional<WrapData> wrap;
};

struct SpringData {
  std::string name;
  ElbowBody a_body = ElbowBody::kRadius, b_body = ElbowBody::kUlna;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double stiffness_N_per_m = 0.0;
  std::vector<int> specimens;  // present in these specimens (1-based)
};

struct SpecimenData {
  double initial_flexion = 0.0;                 // rad (Table 3.2)
  double flexion_min = 0.0, flexion_max = 0.0;  // rad (Table 3.2, for the report)
};

struct ElbowDescription {
  std::string source;
  BoneData humerus, ulna, radius;
  // Origins of the ulna and radius frames in the humerus frame at full extension.
  Eigen::Vector3d ulna_origin_at_extension = Eigen::Vector3d::Zero();
  Eigen::Vector3d radius_origin_at_extension = Eigen::Vector3d::Zero();
  Eigen::Vector3d humerus_hinge = Eigen::Vector3d::Zero();         // humerus frame
  Eigen::Vector3d ulna_universal_joint = Eigen::Vector3d::Zero();  // ulna frame
  double ram_amplitude = 0.0, rotation_amplitude = 0.0, frequency_Hz = 0.0;
  double ramp_fraction = 0.25;  // of a period: amplitude brought in smoothly from rest
  double settle_s = 0.0, time_step_s = 0.0;
  double gravity = 9.81;
  double ligament_reference_strain = 0.0;  // strain of each bundle at the initial posture
  double toe_strain = 0.03;
  // eps_l of the linear-ligament variant: Rahman's 3e-11 unless the file sets
  // ligament_law.linear_variant_toe_strain (a wider toe smooths the kink at the slack length).
  double linear_variant_toe_strain = 3e-11;
  double ligament_damping_N_s_per_m = 0.0;
  double damping_ramp_strain = 0.0;  // damping brought in over strain 0..this once taut
  double cartilage_thickness = 0.0;  // on each side
  ContactLawData cartilage_law, bone_law;
  std::vector<Articulation> articulations;
  std::vector<LigamentData> ligaments;
  std::vector<SpringData> springs;
  SpringData triceps;
  double triceps_initial_tension_N = 0.0;
  std::array<SpecimenData, 3> specimens{};
};

// Throws InputError "FILE:LINE: 'field': ..." for malformed or unknown fields.
ElbowDescription read_elbow_description(const std::string& path);

}  // namespace jointload::upperlimb
