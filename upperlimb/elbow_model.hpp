#pragma once
// upperlimb::ElbowModel — an ElbowDescription (elbow_description.hpp: frames, tester) compiled for
// one specimen and model variant into a dynamics::ForwardModel with force elements
// (dynamics/force_elements.hpp) and the two rams as coordinate drives.
//
// Bodies and coordinates (11; the engine's body frames sit at each mass centre with the bone's
// anatomical axes):
//   0 top ram      prismatic, vertical, driven: s(t)             (coordinate 0)
//   1 humerus      revolute about the hinge axis (horizontal, parallel to the flexion axis)
//   2 bottom ram   revolute about the vertical, driven: psi(t)   (coordinate 2)
//   3 cross        universal joint, first axis (horizontal, parallel to the flexion axis)
//   4 ulna         universal joint, second axis (horizontal, perpendicular to the first)
//   5 radius       free (translation in ground axes, body-fixed X-Y-Z angles), coordinates 5-10
// The rams and the cross carry a token mass (10 g, they are driven or nearly massless).
// Ground: origin at the universal joint centre at the start, y up (the hinge-to-universal-joint
// line at the start), z horizontal along the flexion axis; gravity -g y.
//
// Drives: s(t) = -A h(t') sin(w t'), psi(t) = Psi h(t') sin(w t'), t' = t - settle, w = 2 pi f,
// h a cubic smooth step from 0 (t' = 0) to 1 (t' = ramp_fraction / f), 0 before: the rams start
// from rest at neutral (the top ram going down first: flexion) with continuous acceleration.
//
// Ligament placement (the documents give no attachment coordinates; see the model file): each
// bundle with a zero-load length L0 from Table 3.3 keeps its origin and has its insertion moved
// along the straight line from the origin through the anatomical insertion site to the distance
// L0 (1 + reference_strain) at the initial posture; a bundle without L0 (annular) gets
// L0 = (path length at the initial posture) / (1 + reference_strain). IOM and DRUJ springs are
// tension-only with their free length the initial length; the triceps free length makes its
// initial tension the described one. Every spring element, ligament or linear, gets the ligament
// damping (Rahman: "a damping coefficient of 0.5 Ns/mm was included in each spring element"),
// brought in over the strain 0..damping_ramp_strain after the bundle becomes taut
// (forces/ligament_law.hpp): a sharp onset makes the tension jump by c Ldot, a discontinuity in
// the state that Newton cannot step across (it failed on specimen 2's linear variant).
#include <string>
#include <vector>

#include "dynamics/forward_model.hpp"
#include "upperlimb/elbow_description.hpp"

namespace jointload::upperlimb {

inline constexpr int kElbowCoordinates = 11;
inline constexpr int kElbowAlgebraic = 2;  // the two drive multipliers
inline constexpr int kRamCoordinate = 0, kRotationCoordinate = 2;

struct ElbowVariant {
  bool wrapping = true;
  bool toe_region = true;  // false: Rahman's linear ligament, eps_l = 3e-11
  std::string label() const;
};

enum class ElementRole { kLigament, kSpring, kTriceps, kCartilageContact, kBoneContact };

struct ElbowElement {
  std::string name;
  ElementRole role;
  double zero_load_length_m = 0.0;  // ligaments: L0 used; springs: free length
};

struct ElbowModel {
  dynamics::ForwardModel model;
  int specimen = 1;  // 1-based
  ElbowVariant variant;
  kane::BodyId humerus, ulna, radius;
  // Anatomical origin of each bone from its mass centre, body axes (= -mass centre).
  Eigen::Vector3d humerus_origin, ulna_origin, radius_origin;
  std::vector<ElbowElement> elements;  // in the model's force-element order
  double initial_flexion = 0.0, flexion_min = 0.0, flexion_max = 0.0;  // Table 3.2, rad
  double period_s = 0.0, settle_s = 0.0, time_step_s = 0.0;
  double triceps_free_length_m = 0.0;
};

// Throws InputError for a specimen outside 1..3, std::runtime_error naming the bundle for a path
// that cannot be built at the initial posture.
ElbowModel build_elbow_model(const ElbowDescription& description, int specimen,
                             const ElbowVariant& variant);

// Body-fixed X-Y-Z Cardan angles (q1, q2, q3) of a rotation R = Rx(q1) Ry(q2) Rz(q3) [rad].
Eigen::Vector3d body_xyz_angles(const Eigen::Matrix3d& r);

}  // namespace jointload::upperlimb
