#pragma once
// The per-frame physics of the gait-lab knee model (data/models/mocap_knee.yaml), driven by a
// prepared motion-capture trial (lowerlimb/mocap_trial.hpp). Body axes are the ISB anatomical
// axes of kinematics_input/anatomical_frames.hpp (x anterior, y superior, z to the subject's
// right, both legs); the femur's origin is the hip centre, the tibia's the knee centre.
//
// mocap_motion (motion): the femur and tibia move as the trial's poses at time t (trial seconds;
//   t must be an analysed frame's time), with the five-point derivatives; the foot is a massless
//   link, so its ground reaction reaches the tibia at the ankle centre. Keys: tibia, femur
//   (bodies), ground_force, ground_moment (inputs of known loads on the tibia: the force [N] and
//   the moment about the ankle centre [N m], lab axes). Quantities: flexion, knee_adduction,
//   knee_internal_rotation, hip_flexion, hip_adduction, hip_internal_rotation [rad, Grood &
//   Suntay, kinematics_input/joint_angles.hpp signs], foot_loaded (1 or 0).
//
// morrison_reduction: the muscle that carries the net knee flexion-extension moment, chosen per
//   frame by its sign (Morrison 1970: the extensors when it extends, the flexors when it flexes).
//   The net moment is that of the thigh on the shank about the tibiofemoral contact point, along
//   the tibia's z (flexion) axis, from the shank's Newton-Euler equations with the ground reaction
//   (+ extending). Extending: Outten's extensor mechanism — the patellar ligament (the unknown
//   `muscle`, at the tibial tuberosity) and the massless patella (lowerlimb/patella.hpp) with the
//   ligament angle and patellar tilt from lowerlimb/patellar_curves.hpp against flexion; the
//   quadriceps pulls the patellar base toward the quadriceps origin on the femur. Flexing: the
//   hamstrings (semimembranosus, semitendinosus, biceps femoris long and short heads) or, when the
//   ankle's net moment plantarflexes during stance, the gastrocnemius (medial and lateral heads) —
//   Morrison's choice —, with lines of action from lowerlimb/flexor_lines.hpp (Delp et al. 1990,
//   gait2392), the group's tension shared in proportion to each muscle's maximum isometric force;
//   the unknown is then the group's first muscle's tension and the others are dependent loads.
//   `flexors: hamstrings | gastrocnemius` forces one group for every flexing frame.
//   Option gastrocnemius_ankle_share (0 = off, Morrison as above): in stance, when the ankle's net
//   moment plantarflexes, the gastrocnemius (both heads) carries this share of it on its own lines
//   (moment arm about the ankle centre from the lines) as a known load on the shank (at the
//   calcaneus) and the femur; the knee moment left after its contribution picks the quadriceps
//   or the hamstrings by its sign. This goes beyond Morrison's one group per frame; see
//   data/parameters/mocap_knee.yaml for the share.
//   Keys: muscle (unknown), quadriceps, patellofemoral_normal, patellofemoral_ml (dependent loads
//   on the femur), patella_midpoint, contact (points), flexor_tibial (3 dependent loads on the
//   tibia), flexor_femoral (2 on the femur), gastrocnemius_tibial (1 on the tibia),
//   gastrocnemius_femoral (2 on the femur), gastrocnemius_ankle_share, tibial_tuberosity_m (tibia),
//   quadriceps_origin_m (femur), ligament_length_m, patella_length_m, max_isometric_force_N
//   {semimembranosus, semitendinosus, biceps_femoris_long, biceps_femoris_short,
//   gastrocnemius_medial, gastrocnemius_lateral}, flexors (morrison | hamstrings | gastrocnemius),
//   lateral (quantities whose component along the leg's lateral axis is wanted: NAME.lateral =
//   +NAME on a right leg, -NAME on a left one, since z points right on both). Quantities:
//   knee_extension_moment [N m], ankle_plantarflexion_moment [N m] (on the foot by the shank),
//   muscle_group (1 quadriceps, 2 hamstrings, 3 gastrocnemius), patellar_ligament, hamstrings,
//   gastrocnemius [N, tension; 0 when not carrying], gastrocnemius_from_ankle [N],
//   patella.pl_to_quadriceps, patella.pfn_to_quadriceps (0 when the extensors do not carry),
//   contact_ap [m, + anterior of the knee centre], ground_posterior, ground_superior,
//   ground_lateral [N, tibia axes], and NAME.lateral for each `lateral` entry.
// The medial/lateral split is the shared compartment_split element
// (lowerlimb/compartment_split.hpp, registered here too): two contacts intercondylar_distance_m
// apart, symmetric about the contact.
#include <memory>

#include "lowerlimb/mocap_trial.hpp"
#include "model/compile.hpp"

namespace jointload::lowerlimb {

struct MocapContext {
  std::shared_ptr<const MocapTrialData> trial;
};

void register_mocap_elements(model::ElementRegistry& registry, const MocapContext& context);

}  // namespace jointload::lowerlimb
