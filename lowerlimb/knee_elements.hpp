#pragma once
// The knee physics that model descriptions name (`motion:` / `elements:` types, model/compile.hpp),
// for Outten's model (data/models/outten2005_knee.yaml). Frames, the mirror and signs:
// lowerlimb/conventions.hpp. Each type's YAML keys are listed with it; every key is required.
//
// outten_registration (motion): the tibia turns about `pivot` (the ankle centre, fixed at N's
//   origin, as Outten's v_TG = 0 implies) by the registration's space-fixed 1-2-3 angles (plus the
//   fluoroscope rotation about N3); the femur follows from its body-fixed 3-2-1 orientation on the
//   tibia (-flexion, b2, b1) and the centroid-to-centroid vector, all mirrored onto the canonical
//   frame. Keys: tibia, femur (bodies), pivot, tibial_centroid, femoral_centroid (points).
//   Quantities: flexion [rad], contact_medial_ap, contact_lateral_ap [m, + anterior],
//   patellar_ligament_angle, patella_tilt [rad] (registration channels at t, SI); when the
//   kinematics have them, contact_medial_ml, contact_lateral_ml [m, + lateral] (mirrored), which
//   compartment_split (lowerlimb/compartment_split.hpp, registered here too) then uses.
// outten_contact: one contact point, the mean of the medial and lateral contacts (Outten 2.1.3),
//   on the plateau at `plateau_midpoint_m` (tibia axes, from the tibial origin) moved by the
//   mean AP position (+ anterior = -Tib1) and placed at `ml_m` (+ lateral) across.
//   Keys: point, plateau_midpoint_m, ml_m. Quantity: contact_ap [m].
// outten_patella: the massless patella (lowerlimb/patella.hpp) in the tibia's sagittal plane: the
//   patellar ligament's direction, the patella's midpoint, and the dependent loads on the femur
//   (quadriceps, patellofemoral normal and ML) as multiples of F_PL. The quadriceps line makes
//   theta_Q = at_t0 + per_unit_t * t (deg) with the femoral axis (Outten eq. 2.2.11).
//   Keys: patellar_ligament (unknown), quadriceps, patellofemoral_normal, patellofemoral_ml
//   (dependent loads), patella_midpoint (point), tibial_tuberosity_m, ligament_length_m,
//   patella_length_m, quadriceps_angle_deg {at_t0, per_unit_t}. Quantities:
//   patella.pl_to_quadriceps (F_PL / F_Q), patella.pfn_to_quadriceps (F_PFn / F_Q). A frame whose
//   quadriceps line is (nearly) perpendicular to the patella has no statics: its status says so.
#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/subject.hpp"
#include "model/compile.hpp"

namespace jointload::lowerlimb {

// What the registration-driven knee needs beyond its description: the subject (side, facing,
// fluoroscope rotation) and its fitted kinematics. Both are copied into the elements.
struct RegistrationContext {
  kin::Subject subject;
  kin::FittedKinematics kinematics;
};

// Adds outten_registration, outten_contact and outten_patella to `registry`.
void register_knee_elements(model::ElementRegistry& registry, const RegistrationContext& context);

}  // namespace jointload::lowerlimb
