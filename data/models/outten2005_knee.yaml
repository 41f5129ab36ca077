# Outten (2005) 3-D inverse lower-limb model: femur and tibia (rigid bodies) and a massless
# patella solved by statics, 12 unknown loads per frame, driven by fluoroscopic registration.
# The format is documented in model/description.hpp; the frames, the side/facing mirror and every
# sign in lowerlimb/conventions.hpp; the numbers (and how the thesis's inconsistencies were
# resolved) in ../parameters/outten2005.yaml, which a subject's `parameters:` file is layered over.
format: jointload-model-1
name: outten2005_knee
title: "Outten (2005) knee: femur, tibia, massless patella; 12 unknowns per frame"
parameters: ../parameters/outten2005.yaml
gravity_m_s2: [0, "-$gravity_m_s2", 0]     # N2 superior
reference_time: 0                          # full extension: the ligaments' reference lengths

# Body axes are the anatomical axes (canonical left knee: +1 posterior, +2 superior, +3 lateral);
# each body's origin is its knee joint centre (KJC), where the landmark tables are measured from.
bodies:
  tibia:
    mass_kg: $shank.mass_kg
    mass_centre_m: {along: $tibia_landmarks_m.malleoli_midpoint, distance_m: $shank.mass_centre_from_knee_m}
    inertia_kg_m2: {frustum: $shank.frustum}
  femur:
    mass_kg: $thigh.mass_kg
    mass_centre_m: {along: $femur_landmarks_m.hip_centre, distance_m: $thigh.mass_centre_from_knee_m}
    inertia_kg_m2: {frustum: $thigh.frustum}

points:
  TG_ankle_centre: {body: tibia, at_m: $tibia_landmarks_m.ankle_centre}
  tibiofemoral_contact: {body: tibia, at_m: $tibia_landmarks_m.plateau_midpoint}   # moved every frame
  tibial_tuberosity: {body: tibia, at_m: $tibia_landmarks_m.tibial_tuberosity}
  patella_midpoint: {body: tibia, at_m: $tibia_landmarks_m.tibial_tuberosity}      # moved every frame
  tibial_component_centroid: {body: tibia, at_m: $tibia_landmarks_m.component_centroid}
  medial_malleolus: {body: tibia, at_m: $tibia_landmarks_m.medial_malleolus}
  lateral_malleolus: {body: tibia, at_m: $tibia_landmarks_m.lateral_malleolus}
  hip_centre: {body: femur, at_m: $femur_landmarks_m.hip_centre}
  quadriceps_origin: {body: femur, at_m: $femur_landmarks_m.quadriceps_origin}
  femoral_component_centroid: {body: femur, at_m: $femur_landmarks_m.component_centroid}
  greater_trochanter: {body: femur, at_m: $femur_landmarks_m.greater_trochanter}
  medial_epicondyle: {body: femur, at_m: $femur_landmarks_m.medial_epicondyle}
  lateral_epicondyle: {body: femur, at_m: $femur_landmarks_m.lateral_epicondyle}

# Auxiliary speeds U1-U12 (Outten eq. 2.2.14-2.2.17): zero in the real motion, one per unknown.
# Outten's U1-U3 also carry the femur along with the tibial contact point; that adds multiples of
# equations 10-12 to equations 1-3 (row operations), so the solution is the same.
speeds:
  - {name: U1, rotate: [tibia], about: N1, through: TG_ankle_centre}
  - {name: U2, rotate: [tibia], about: N2, through: TG_ankle_centre}
  - {name: U3, rotate: [tibia], about: N3, through: TG_ankle_centre}
  - {name: U4, rotate: [femur], about: N1, through: tibiofemoral_contact}
  - {name: U5, rotate: [femur], about: N2, through: tibiofemoral_contact}
  - {name: U6, rotate: [femur], about: N3, through: tibiofemoral_contact}
  - {name: U7, translate: [tibia, femur], along: N1}
  - {name: U8, translate: [tibia, femur], along: N2}
  - {name: U9, translate: [tibia, femur], along: N3}
  - {name: U10, translate: [femur], along: N1}
  - {name: U11, translate: [femur], along: N2}
  - {name: U12, translate: [femur], along: N3}

unknowns:
  - {name: F_H1, force: femur, at: hip_centre, along: N1, meaning: "pelvis on femur"}
  - {name: F_H2, force: femur, at: hip_centre, along: N2, meaning: "pelvis on femur"}
  - {name: F_H3, force: femur, at: hip_centre, along: N3, meaning: "pelvis on femur"}
  - {name: T_H1, torque: femur, about: N1, meaning: "pelvis on femur"}
  - {name: T_H2, torque: femur, about: N2, meaning: "pelvis on femur"}
  - {name: T_H3, torque: femur, about: N3, meaning: "pelvis on femur"}
  - {name: F_TF1, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.1, meaning: "femur on tibia"}
  - {name: F_TF2, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.2, meaning: "femur on tibia"}
  - {name: F_TF3, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.3, meaning: "femur on tibia"}
  - {name: T_TF1, torque: tibia, reaction_on: femur, about: tibia.1, meaning: "femur on tibia (no Tib3 torque: Outten 2.1.2)"}
  - {name: T_TF2, torque: tibia, reaction_on: femur, about: tibia.2, meaning: "femur on tibia"}
  - {name: F_PL, force: tibia, at: tibial_tuberosity, along: tibia.2, meaning: "patellar ligament tension; direction set every frame by the patella"}

known_loads:
  - {name: ground_reaction, force: tibia, at: TG_ankle_centre, input: ground_reaction, frame: ground}

# Loads of the patella on the femur, linear in F_PL (coefficients from the patella's statics).
dependent_loads:
  - {name: quadriceps, force: femur, at: quadriceps_origin, along: -femur.2}
  - {name: patellofemoral_normal, force: femur, at: patella_midpoint, along: tibia.1}
  - {name: patellofemoral_ml, force: femur, at: patella_midpoint, along: -tibia.3}

ligaments:
  bundles: $ligaments
  attachments: {femoral_m: femur, tibial_m: tibia}
  law: quadratic
  stiffness: stiffness_N
  reference_length_ratio: extension_ratio
  group: cruciate

motion:
  type: outten_registration       # lowerlimb/knee_elements.hpp
  tibia: tibia
  femur: femur
  pivot: TG_ankle_centre          # v_TG = 0 (Outten): the tibia turns about the ankle centre
  tibial_centroid: tibial_component_centroid
  femoral_centroid: femoral_component_centroid

elements:
  - {type: outten_contact, point: tibiofemoral_contact, plateau_midpoint_m: $tibia_landmarks_m.plateau_midpoint, ml_m: $contact_ml_m}
  # Medial/lateral compartments (lowerlimb/compartment_split.hpp): the registration's contact ML
  # channels when it has both, else intercondylar_distance_m apart about the plateau midpoint.
  - type: compartment_split
    axial_force: F_TF2
    ap_torque: T_TF1
    lateral_sign: 1                 # canonical frame: tibia 3 axis lateral
    reference_ml_m: $contact_ml_m   # where F_TF and T_TF act
    medial_ml_m: "-0.5 * $intercondylar_distance_m"
    lateral_ml_m: "0.5 * $intercondylar_distance_m"
  - type: outten_patella
    patellar_ligament: F_PL
    quadriceps: quadriceps
    patellofemoral_normal: patellofemoral_normal
    patellofemoral_ml: patellofemoral_ml
    patella_midpoint: patella_midpoint
    tibial_tuberosity_m: $tibia_landmarks_m.tibial_tuberosity
    ligament_length_m: $patella.ligament_length_m
    patella_length_m: $patella.length_m
    quadriceps_angle_deg: $quadriceps_angle_deg
  - type: time_polynomial_input   # Outten eq. 2.2.5-2.2.7, t in [0, 1]
    input: ground_reaction
    coefficients: [$ground_reaction_N.posterior, $ground_reaction_N.superior, $ground_reaction_N.lateral]

# Columns of loads.csv; signs are lowerlimb/conventions.hpp section 4 (the thesis's captions).
outputs:
  - {column: t, value: time, meaning: "deep-knee-bend time, 0 to 1 (Outten eq. 2.2.1)"}
  - {column: flexion_deg, value: flexion, unit: deg}
  - {column: contact_ap_mm, value: contact_ap, unit: mm, meaning: "mean contact on the plateau, + anterior"}
  - {column: tf_ap_N, value: -F_TF1, unit: N, normalise: body_weight, frame: tibia, meaning: "+ posteriorly directed force on the femur by the tibia"}
  - {column: tf_axial_N, value: -F_TF2, unit: N, normalise: body_weight, frame: tibia, meaning: "+ compression along the tibial long axis"}
  - {column: tf_ml_N, value: F_TF3, unit: N, normalise: body_weight, frame: tibia, meaning: "+ medially directed force on the femur by the tibia"}
  - {column: tf_resultant_N, norm: [F_TF1, F_TF2, F_TF3], unit: N, normalise: body_weight}
  - {column: tf_medial_N, value: tf_medial, unit: N, normalise: body_weight, frame: tibia, meaning: "+ compressive, medial contact (two-point split of tf_axial and the valgus torque)"}
  - {column: tf_lateral_N, value: tf_lateral, unit: N, normalise: body_weight, frame: tibia, meaning: "+ compressive, lateral contact"}
  - {column: tf_lift_off, value: tf_lift_off, meaning: "0 both compressed; 1 the medial contact would pull (lift-off), 2 the lateral, 3 both"}
  - {column: contact_medial_ml_mm, value: compartment.medial_ml, unit: mm, frame: tibia, meaning: "medial contact, + lateral of the plateau midpoint"}
  - {column: contact_lateral_ml_mm, value: compartment.lateral_ml, unit: mm, frame: tibia, meaning: "lateral contact, + lateral of the plateau midpoint"}
  - {column: tf_torque_valgus_Nm, value: -T_TF1, unit: Nm, normalise: body_weight_metre, frame: tibia, meaning: "+ valgus-inducing, on the tibia by the femur"}
  - {column: tf_torque_internal_Nm, value: -T_TF2, unit: Nm, normalise: body_weight_metre, frame: tibia, meaning: "+ internal rotation of the tibia, on the tibia by the femur"}
  - {column: hip_ap_N, value: F_H1, unit: N, normalise: body_weight, frame: ground, meaning: "+ posterior, pelvis on femur"}
  - {column: hip_si_N, value: -F_H2, unit: N, normalise: body_weight, frame: ground, meaning: "+ downward, pelvis on femur"}
  - {column: hip_ml_N, value: -F_H3, unit: N, normalise: body_weight, frame: ground, meaning: "+ medial, pelvis on femur"}
  - {column: hip_resultant_N, norm: [F_H1, F_H2, F_H3], unit: N, normalise: body_weight}
  - {column: hip_torque_abduction_Nm, value: -T_H1, unit: Nm, normalise: body_weight_metre, frame: ground, meaning: "+ abducting the femur"}
  - {column: hip_torque_internal_Nm, value: -T_H2, unit: Nm, normalise: body_weight_metre, frame: ground, meaning: "+ internally rotating the femur"}
  - {column: hip_torque_extension_Nm, value: T_H3, unit: Nm, normalise: body_weight_metre, frame: ground, meaning: "+ extending the femur"}
  - {column: patellar_ligament_N, value: F_PL, unit: N, normalise: body_weight, meaning: "tension"}
  - {column: quadriceps_N, value: quadriceps, unit: N, normalise: body_weight, meaning: "tension"}
  - {column: pf_normal_N, value: patellofemoral_normal, unit: N, normalise: body_weight, meaning: "+ compressive, femur on patella, normal to the patella"}
  - {column: pf_ml_N, value: patellofemoral_ml, unit: N, normalise: body_weight, frame: tibia, meaning: "+ medially directed force on the femur"}
  - {column: pl_to_quadriceps, value: patella.pl_to_quadriceps, meaning: "F_PL / F_Q"}
  - {column: pfn_to_quadriceps, value: patella.pfn_to_quadriceps, meaning: "F_PFn / F_Q"}
  - {column: ground_posterior_N, value: ground_reaction.1, unit: N, normalise: body_weight, frame: ground}
  - {column: ground_superior_N, value: ground_reaction.2, unit: N, normalise: body_weight, frame: ground}
  - {column: ground_lateral_N, value: ground_reaction.3, unit: N, normalise: body_weight, frame: ground}
  - per_ligament:
      - {suffix: _length_mm, value: length, unit: mm}
      - {suffix: _strain, value: strain, meaning: "(L - L0) / L0"}
      - {suffix: _N, value: force, unit: N, normalise: body_weight, meaning: "tension"}
