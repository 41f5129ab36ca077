#pragma once
// From a motion-capture trial and a gait-lab subject to what the mocap knee model
// (data/models/mocap_knee.yaml, lowerlimb/mocap_elements.hpp) needs per marker frame: the femur
// and tibia poses with their velocities and accelerations, the foot pose, the Grood & Suntay hip
// and knee angles, and the ground reaction of the leg's foot carried to the ankle centre.
//
// Steps (each adds a line to `notes` for the run's report.md):
//  1. conditioning (kinematics_input/trial_conditioning.hpp): gaps filled, markers and plates
//     low-pass filtered at the subject's cut-offs (6 Hz by default, the same for both), contact
//     threshold (20 N default);
//  2. segment poses and joint centres (kinematics_input/segment_kinematics.hpp);
//  3. plate-foot assignment (kinematics_input/force_plate.hpp): the stances of the leg of
//     interest; none is an error (no plate under the foot), and so is the foot standing on the
//     ground, by its markers, with no plate under it inside the analysed span;
//  4. ground reaction per marker frame: the plates' samples resampled at the frame times, summed
//     over the plates this foot stands on; force F at the COP p with free moment T, carried
//     through the massless foot to the ankle centre A: force F and moment (p - A) x F + T (lab);
//     zero in swing;
//  5. derivatives by five-point central differences (fourth order) on the frame clock: the
//     origin's position directly; the rotation through the body-frame rotation vector
//     phi_k = log(R_f^T R_{f+k}), whose first and second derivatives at k = 0 are exactly the
//     body angular velocity and angular acceleration (R(t+s) = R(t) exp(phi(s)), d exp at 0 = I).
//     The markers were already filtered (step 1), so no second smoothing is applied. Frames
//     within two frames of a pose gap or of the trial's ends have no derivatives and are not
//     analysed.
#include <optional>
#include <string>
#include <vector>

#include "kinematics_input/force_plate.hpp"
#include "kinematics_input/mocap_subject.hpp"
#include "kinematics_input/motion_capture.hpp"
#include "kinematics_input/segment_kinematics.hpp"

namespace jointload::lowerlimb {

// The motion of a body frame's origin (lab axes; SI).
struct OriginMotion {
  kin::RigidTransform pose;  // lab_from_anatomical
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
};

struct MocapFrame {
  int frame = 0;  // marker frame (0-based)
  double time_s = 0.0;
  kin::RigidTransform pelvis;  // origin: pelvis frame origin (ASIS midpoint)
  OriginMotion femur;          // origin: hip centre
  OriginMotion tibia;          // origin: knee centre
  kin::RigidTransform foot;    // origin: ankle centre
  Eigen::Vector3d ankle_centre = Eigen::Vector3d::Zero();      // lab (the tibia's copy)
  bool loaded = false;                                         // a plate carries the foot
  Eigen::Vector3d ground_force_N = Eigen::Vector3d::Zero();    // on the foot, lab
  Eigen::Vector3d ground_moment_Nm = Eigen::Vector3d::Zero();  // about the ankle centre, lab
  Eigen::Vector3d cop_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  kin::JointAngles knee, hip;  // Grood & Suntay, rad
};

struct MocapTrialOptions {
  bool filter = true;  // false: no low-pass filter (synthetic checks "before filtering")
  // Overrides of the subject's conditioning (unset: the subject's, else the defaults).
  std::optional<double> cutoff_hz, threshold_N;
  // The foot on the ground with no plate under it is an error (step 3); tests of swing-only
  // synthetic trials turn it off.
  bool require_plate = true;
};

struct MocapTrialData {
  std::string source;
  kin::Side side = kin::Side::Right;
  double mass_kg = 0.0;
  int vertical_axis = 2;
  kin::SegmentModel segment_model;
  std::vector<MocapFrame> frames;    // analysed frames, in time order
  std::vector<kin::Stance> stances;  // of the leg of interest, in time order
  double marker_rate_hz = 0.0;
  double marker_cutoff_hz = 0.0, plate_cutoff_hz = 0.0;  // 0: not filtered
  std::vector<std::string> notes;
};

MocapTrialData prepare_mocap_trial(kin::MotionCaptureTrial trial, const kin::MocapSubject& subject,
                                   const MocapTrialOptions& options = {});

// Five-point derivatives of per-frame poses at uniform spacing h (step 5 above): frames [2, n-3]
// get velocities and accelerations; `valid[f]` false breaks the stencil. Exposed for tests.
bool differentiate_pose(const std::vector<kin::RigidTransform>& poses,
                        const std::vector<bool>& valid, int frame, double h, OriginMotion& out);

}  // namespace jointload::lowerlimb
