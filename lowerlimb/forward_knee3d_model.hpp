#pragma once
// Engin & Moeinzadeh's 3-D dynamic knee (report pp. 79-90, eq. 53-84), never solved in the report,
// on the engine's forward dynamics (dynamics/forward_model.hpp). This header owns the 3-D knee's
// conventions; forward_knee3d_* files point here.
//
// Bodies and coordinates (SI: m, rad, kg, N, s):
//  - Femur fixed (ground), frame (x, y, z) of the surface tables: y along the femoral axis,
//    pointing distally (the condyles lie at y ~ +20 cm, Table 4-5's a00), z medial, x = y x z
//    posterior (choices below).
//  - Tibia free: q = (x0, y0, z0, a1, a2, a3), its centre of mass in femur components and the
//    body-fixed z-x-y Euler angles (kane::RotationSequence::BodyZXY) of the tibia frame
//    (x', y', z') from the femur's: a1 about z (flexion-extension), a2 about the new x'
//    (varus-valgus), a3 about y' (axial rotation). The sequence is singular only at a2 = +-90 deg
//    (a tibia lying sideways), far from any knee motion; the report's z-x-z sequence is singular at
//    theta = 0, which is full extension with aligned axes, where this model starts.
//    A tibia point rho' is at r = r0 + R(a1, a2, a3) rho'.
//  - Anatomical angles of a model (Knee3dModel::flexion_sign, flexion_zero_rad):
//      flexion = flexion_sign (a1 - flexion_zero), varus = varus_sign a2,
//      internal rotation = internal_sign a3.
//    Engin's knee (x posterior, y distal, z medial): flexion moves the distal tibia posteriorly,
//    i.e. a1 < 0: flexion = -a1; a2 > 0 turns y' toward +z (medial): varus = +a2; a3 > 0 turns the
//    tibia's posterior side laterally (anterior side medially): internal rotation = +a3.
//  - Contacts: two dynamics::SurfaceContact, medial and lateral (index Condyle), femoral surface
//    A (outward +1: material at y < f, proximal) and tibial surface B (outward -1: material at
//    y' > g, distal). Rigid, frictionless; lambda > 0 presses (compression). 6 + 2 x 5 = 16
//    unknowns per step, the report's count.
//  - Ligament bundles: straight, tension only, forces::LigamentLaw (Outten's F = k eps^2 with
//    eps = (L - L0)/L0), between a femoral origin (femur frame) and a tibial insertion (tibia
//    frame). Reference length L0 either the length at the start pose (Engin's rule: zero strain
//    at t = 0, the 2-D model's) or Outten's extension ratio L(full extension)/L0 (bundles
//    pre-strained or slack at the start).
//  - Load pulse: a follower force through the tibial centre of mass and a torque, both constant
//    in tibia axes, times the time shape of forward_pulse.hpp (rectangular or decaying sine):
//    anterior-posterior force along -x' (the 2-D model's extending pulse: anterior), varus-valgus
//    torque about x', axial torque about y'.
//
// Choices where the report is silent (README "Engin's 3-D knee"):
//  - The x' flip. The report calls x "posterior-anterior" and x' "anterior-posterior". The tables
//    decide: in both bones the medial surface fits lie at z > 0 and the lateral ones at z < 0
//    (femur: medial condyle's distal-most point at z = +1.5 cm, lateral at -1.9 cm; tibia:
//    medial plateau sensible for z' in [1, 3] cm, lateral in [-3, 0]), and both y axes point
//    distally (a00 of the femur +19.5, of the tibia -20.7 cm). A flip of x' against x with y' along
//    y would flip z' too (right-handed frames) and put the medial plateau under the lateral
//    condyle. So x' is not flipped: at extension the two frames are parallel.
//  - Which way x points. Both condyle fits rise steeply toward +x (lateral at z = -1 cm:
//    f = 21.4, 19.7, 13.9 cm at x = 0, 1, 2 cm) and stay flat toward -x (21.2-21.5 cm out to
//    x = -3 cm). The posterior condyles are the tightly curved side that the contact rolls onto
//    in flexion, so +x is posterior; with +x anterior the femur would offer no surface to flex on.
//    With y distal and z medial, x posterior makes the fits a left knee in right-handed frames.
#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

#include "dynamics/forward_model.hpp"
#include "forces/contact_geometry.hpp"
#include "forces/ligament_law.hpp"
#include "lowerlimb/forward_pulse.hpp"

namespace jointload::lowerlimb {

enum Condyle { kMedial = 0, kLateral = 1 };
inline constexpr int kCondyleCount = 2;
inline constexpr std::array<const char*, kCondyleCount> kCondyleNames = {"medial", "lateral"};

struct Knee3dLigament {
  std::string name;
  Eigen::Vector3d femur_origin = Eigen::Vector3d::Zero();     // femur frame [m]
  Eigen::Vector3d tibia_insertion = Eigen::Vector3d::Zero();  // tibia frame [m]
  forces::LigamentLaw law;       // reference length set from the start pose or the extension ratio
  double extension_ratio = 1.0;  // Outten: L(full extension) / L0
};

struct Knee3dModel {
  // By Condyle: femoral surface (femur frame, outward +1) and tibial (tibia frame, outward -1).
  std::array<forces::PolynomialSurface, kCondyleCount> femur_surfaces, tibia_surfaces;
  std::vector<Knee3dLigament> ligaments;
  double tibia_mass_kg = 0.0;
  Eigen::Matrix3d tibia_inertia_kgm2 = Eigen::Matrix3d::Zero();  // central, tibia axes
  // Anatomical angles from the Euler angles (header): Engin's knee -1, 0, +1, +1.
  double flexion_sign = -1.0, flexion_zero_rad = 0.0, varus_sign = 1.0, internal_sign = 1.0;
};

// The pulse: force and torque amplitudes in tibia axes (force through the centre of mass), with
// the time shape of LoadPulse (amplitude_N and moment_Nm of `shape` unused).
struct Knee3dPulse {
  LoadPulse shape;  // shape and duration
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

// Pose of the tibia and the contacts: q (6, header) and per condyle the patch coordinates
// (u_a, v_a) on the femur and (u_b, v_b) on the tibia, i.e. (x, z) and (x', z') [m].
struct Knee3dPose {
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();
  std::array<Eigen::Vector4d, kCondyleCount> patch{Eigen::Vector4d::Zero(),
                                                   Eigen::Vector4d::Zero()};
};

// Anatomical angles of a pose [deg].
struct Knee3dAngles {
  double flexion_deg = 0.0, varus_deg = 0.0, internal_rotation_deg = 0.0;
};
Knee3dAngles anatomical_angles(const Knee3dModel& model, const Eigen::Matrix<double, 6, 1>& q);

// The model on the engine: body "tibia" with a Free joint (BodyZXY), the two contacts
// ("medial", "lateral", in Condyle order: algebraic unknowns 5 c .. 5 c + 4), every ligament with
// its current law, the pulse as two follower loads. Ligament reference lengths must be set.
struct Knee3dSystem {
  dynamics::ForwardModel model;
  dynamics::BodyId tibia;
  std::vector<dynamics::PointId> femur_points, tibia_points;  // per ligament
};
Knee3dSystem build_knee3d(const Knee3dModel& model, const Knee3dPulse& pulse);

// Where the start pose is pinned: the flexion and axial Euler angles (a1, a3) from the anatomical
// angles, the tibial centre of mass's z0 (medial-lateral), and the mean x' of the two tibial
// contact points (anterior-posterior place on the plateaus) or the centre of mass's x0. The other
// 10 unknowns (y0, x0 or the mean x', a2 and the 8 patch coordinates) follow from the 10 contact
// equations.
struct Knee3dStartSpec {
  double flexion_deg = 0.0;
  double internal_rotation_deg = 0.0;
  double tibia_z_m = 0.0;
  double tibia_contact_x_m = 0.0;
  // Instead of the contacts' mean x', pin the tibial centre of mass's x0 to tibia_x_m (the
  // registration's reference pose: the tibia's centre of mass on the femoral axis).
  bool pin_tibia_x = false;
  double tibia_x_m = 0.0;
};

// Solves the 10 static contact equations (point on both surfaces, normals colinear, for both
// condyles) with the 4 pins of `spec`, by Newton with the exact Jacobian, from `guess`. Throws
// InputError naming `what` when Newton does not converge or a contact leaves its surface's patch.
Knee3dPose solve_contact_pose(const Knee3dModel& model, const Knee3dStartSpec& spec,
                              const Knee3dPose& guess, const std::string& what);

// Ligament lengths at a pose (femur origin to tibial insertion) [m].
std::vector<double> ligament_lengths(const Knee3dModel& model,
                                     const Eigen::Matrix<double, 6, 1>& q);

// A tibia point in femur components.
Eigen::Vector3d tibia_point_in_femur(const Eigen::Matrix<double, 6, 1>& q,
                                     const Eigen::Vector3d& rho);

}  // namespace jointload::lowerlimb
