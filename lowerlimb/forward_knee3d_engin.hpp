#pragma once
// Engin's 3-D knee filled in (conventions: lowerlimb/forward_knee3d_model.hpp): the four knee
// surface fits of Tables 4-5 (data/surfaces/engin1982_surfaces_3d.csv, cm) and Outten's eight
// ligament bundles (Table C.1, data/forward3d/outten2005_ligaments.csv, cm; Abdel-Rahman &
// Hefzy's extension ratios, Li et al.'s stiffness) registered into the surfaces' frames.
//
// Registration (the documents give none; README "Engin's 3-D knee"):
//  - Outten's raw sites are a right knee in (X lateral, Y anterior, Z superior) axes, femoral sites
//    from the knee joint centre, tibial ones from the tibial centre of mass (MCL at X < 0, ACL's
//    tibial site at Y > 0, PCL's at Y < 0). Engin's frames are (x posterior, y distal, z medial).
//    Every site keeps its anatomical direction: (x, y, z) = (-Y, -Z, -X) + offset, a mirror
//    (determinant -1) taking the right knee's sites onto the left knee of the fits.
//  - Offsets from the reference pose (full extension: flexion 0, axial rotation 0, tibial centre
//    of mass on the femoral axis, x0 = reference_tibia_x_m, z0 = 0): J = the
//    midpoint of the two contact points. Femoral sites: Outten's knee joint centre is put
//    knee_centre_above_joint_line_m proximal of J (femur frame). Tibial sites: Outten's plateau
//    level, the mean Z of the four cruciate tibial sites (20.9 cm above the tibial centre of mass;
//    Engin's plateaus are 18.7-20.7 cm from his), is put at J (tibia frame), and Outten's tibial
//    axis (X = Y = 0) through J.
//  - Patches: each fit holds only near its compartment; contacts are kept in
//    x in [-w, w] and, medial, z in [-w/4, 5w/4] (lateral: [-5w/4, w/4]), w = patch_half_width_m
//    (default 4 cm; the fits turn over steeply beyond), a run stops when a contact leaves it.
//  - Tibia: Engin's mass 3.1479 kg, his Iz 4.93719e-2 kg m^2 about both transverse axes, and an
//    axial moment from Hanavan's frustum (Outten Appendix B, Table B.1 shank circumferences 0.3556
//    and 0.2667 m, length 0.4572 m, with Engin's mass): 3.99e-3 kg m^2.
#include <string>

#include "lowerlimb/forward_knee3d_model.hpp"

namespace jointload::lowerlimb {

enum class LigamentReference {
  StartPose,       // L0 = length at the start pose (Engin: zero strain at t = 0; the default)
  ExtensionRatio,  // L0 = L(reference extension pose) / Outten's extension ratio
};

struct EnginKnee3dOptions {
  std::string surfaces_csv;   // default: data_dir()/surfaces/engin1982_surfaces_3d.csv
  std::string ligaments_csv;  // default: data_dir()/forward3d/outten2005_ligaments.csv
  double knee_centre_above_joint_line_m = 0.01;
  double reference_tibia_x_m = 0.0;  // x0 of the reference pose (0: on the femoral axis)
  double patch_half_width_m = 0.04;
  double tibia_mass_kg = 3.1479;
  double tibia_transverse_inertia_kgm2 = 4.93719e-2;
  double tibia_axial_inertia_kgm2 = 3.99e-3;
  double ligament_damping_N_s_per_m = 0.0;
};

// The model with ligament reference lengths from the extension ratio at the reference pose
// (LigamentReference::StartPose replaces them later, set_reference_lengths). Throws InputError
// for an unreadable table or a reference pose that cannot be solved.
Knee3dModel engin_knee3d(const EnginKnee3dOptions& options);
// The reference (full extension) pose used by the registration.
Knee3dPose engin_reference_pose(const Knee3dModel& model, const EnginKnee3dOptions& options);

// L0 of every bundle: its length at `q` (StartPose) or, for ExtensionRatio, its length at the
// reference q divided by the bundle's ratio.
void set_reference_lengths(Knee3dModel& model, LigamentReference reference,
                           const Eigen::Matrix<double, 6, 1>& start_q,
                           const Eigen::Matrix<double, 6, 1>& reference_q);

}  // namespace jointload::lowerlimb
