# Gait-lab knee model: femur and tibia as rigid bodies moving as a motion-capture trial's poses
# (kinematics_input/segment_kinematics.hpp), a massless foot carrying the measured ground reaction
# to the ankle centre, a massless patella, and Morrison's muscle reduction chosen per frame from the
# sign of the net knee moment (lowerlimb/mocap_elements.hpp). 12 unknowns per frame as Outten's
# model: hip force and torque, tibiofemoral contact force (3) and torques (2, none about the
# flexion axis), and the tension of the muscle group that carries the flexion-extension moment.
# Body axes: ISB (x anterior, y superior, z right on both legs); sign conventions of the outputs
# are those of `jointload inverse` (lowerlimb/conventions.hpp section 4), made side-independent
# with the NAME.lateral quantities. Numbers: ../parameters/mocap_knee.yaml, whose first block
# every run replaces with the subject's (de Leva masses and inertias, segment lengths, side,
# gravity along the lab's vertical).
format: jointload-model-1
name: mocap_knee
title: "Gait-lab knee: femur, tibia, massless foot and patella; Morrison's muscle reduction; 12 unknowns per frame"
parameters: ../parameters/mocap_knee.yaml
gravity_m_s2: $gravity_m_s2

bodies:
  tibia:
    mass_kg: $shank.mass_kg
    mass_centre_m: [0, "-$shank.mass_centre_from_proximal_m", 0]
    inertia_kg_m2: ["$shank.inertia_kg_m2.x", "$shank.inertia_kg_m2.y", "$shank.inertia_kg_m2.z"]
  femur:
    mass_kg: $thigh.mass_kg
    mass_centre_m: [0, "-$thigh.mass_centre_from_proximal_m", 0]
    inertia_kg_m2: ["$thigh.inertia_kg_m2.x", "$thigh.inertia_kg_m2.y", "$thigh.inertia_kg_m2.z"]

points:
  hip_centre: {body: femur, at_m: [0, 0, 0]}
  knee_centre: {body: tibia, at_m: [0, 0, 0]}
  ankle_centre: {body: tibia, at_m: [0, "-$tibia_length_m", 0]}
  tibiofemoral_contact: {body: tibia, at_m: [0, "-$tibia_scale * $contact_below_knee_centre_m", 0]}
  muscle_insertion: {body: tibia, at_m: [0, 0, 0]}        # moved every frame
  patella_midpoint: {body: tibia, at_m: [0, 0, 0]}        # moved every frame
  quadriceps_origin:
    body: femur
    at_m: ["$femur_scale * $outten_landmarks_m.quadriceps_origin.anterior",
           "-$femur_length_m + $femur_scale * $outten_landmarks_m.quadriceps_origin.superior",
           "$side_sign * $femur_scale * $outten_landmarks_m.quadriceps_origin.lateral"]
  flexor_tibial_1: {body: tibia, at_m: [0, 0, 0]}         # moved every frame
  flexor_tibial_2: {body: tibia, at_m: [0, 0, 0]}
  flexor_tibial_3: {body: tibia, at_m: [0, 0, 0]}
  flexor_femoral_1: {body: femur, at_m: [0, 0, 0]}
  flexor_femoral_2: {body: femur, at_m: [0, 0, 0]}
  gastrocnemius_tibial: {body: tibia, at_m: [0, 0, 0]}    # moved every frame (calcaneus)
  gastrocnemius_femoral_1: {body: femur, at_m: [0, 0, 0]}
  gastrocnemius_femoral_2: {body: femur, at_m: [0, 0, 0]}

# Auxiliary speeds (zero in the real motion), one per unknown: each body turned about the lab axes
# and translated along them.
speeds:
  - {name: U1, rotate: [tibia], about: N1, through: knee_centre}
  - {name: U2, rotate: [tibia], about: N2, through: knee_centre}
  - {name: U3, rotate: [tibia], about: N3, through: knee_centre}
  - {name: U4, rotate: [femur], about: N1, through: hip_centre}
  - {name: U5, rotate: [femur], about: N2, through: hip_centre}
  - {name: U6, rotate: [femur], about: N3, through: hip_centre}
  - {name: U7, translate: [tibia], along: N1}
  - {name: U8, translate: [tibia], along: N2}
  - {name: U9, translate: [tibia], along: N3}
  - {name: U10, translate: [femur], along: N1}
  - {name: U11, translate: [femur], along: N2}
  - {name: U12, translate: [femur], along: N3}

unknowns:
  - {name: F_H1, force: femur, at: hip_centre, along: femur.1, meaning: "pelvis on femur"}
  - {name: F_H2, force: femur, at: hip_centre, along: femur.2, meaning: "pelvis on femur"}
  - {name: F_H3, force: femur, at: hip_centre, along: femur.3, meaning: "pelvis on femur"}
  - {name: T_H1, torque: femur, about: femur.1, meaning: "pelvis on femur"}
  - {name: T_H2, torque: femur, about: femur.2, meaning: "pelvis on femur"}
  - {name: T_H3, torque: femur, about: femur.3, meaning: "pelvis on femur"}
  - {name: F_TF1, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.1, meaning: "femur on tibia"}
  - {name: F_TF2, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.2, meaning: "femur on tibia"}
  - {name: F_TF3, force: tibia, reaction_on: femur, at: tibiofemoral_contact, along: tibia.3, meaning: "femur on tibia"}
  - {name: T_TF1, torque: tibia, reaction_on: femur, about: tibia.1, meaning: "femur on tibia"}
  - {name: T_TF2, torque: tibia, reaction_on: femur, about: tibia.2, meaning: "femur on tibia (no torque about the flexion axis)"}
  - {name: F_M, force: tibia, at: muscle_insertion, along: tibia.2, meaning: "tension of the muscle carrying the knee moment; line set every frame"}

known_loads:
  - {name: ground_force, force: tibia, at: ankle_centre, input: ground_force, frame: ground}
  - {name: ground_moment, torque: tibia, input: ground_moment, frame: ground}

dependent_loads:
  - {name: quadriceps, force: femur, at: quadriceps_origin, along: -femur.2}
  - {name: patellofemoral_normal, force: femur, at: patella_midpoint, along: tibia.1}
  - {name: patellofemoral_ml, force: femur, at: patella_midpoint, along: -tibia.3}
  - {name: flexor_tibial_1, force: tibia, at: flexor_tibial_1, along: tibia.2}
  - {name: flexor_tibial_2, force: tibia, at: flexor_tibial_2, along: tibia.2}
  - {name: flexor_tibial_3, force: tibia, at: flexor_tibial_3, along: tibia.2}
  - {name: flexor_femoral_1, force: femur, at: flexor_femoral_1, along: femur.2}
  - {name: flexor_femoral_2, force: femur, at: flexor_femoral_2, along: femur.2}
  - {name: gastrocnemius_tibial, force: tibia, at: gastrocnemius_tibial, along: tibia.2}
  - {name: gastrocnemius_femoral_1, force: femur, at: gastrocnemius_femoral_1, along: femur.2}
  - {name: gastrocnemius_femoral_2, force: femur, at: gastrocnemius_femoral_2, along: femur.2}

motion:
  type: mocap_motion
  tibia: tibia
  femur: femur
  ground_force: ground_force
  ground_moment: ground_moment

elements:
  - type: morrison_reduction
    muscle: F_M
    quadriceps: quadriceps
    patellofemoral_normal: patellofemoral_normal
    patellofemoral_ml: patellofemoral_ml
    patella_midpoint: patella_midpoint
    contact: tibiofemoral_contact
    flexor_tibial: [flexor_tibial_1, flexor_tibial_2, flexor_tibial_3]
    flexor_femoral: [flexor_femoral_1, flexor_femoral_2]
    gastrocnemius_tibial: gastrocnemius_tibial
    gastrocnemius_femoral: [gastrocnemius_femoral_1, gastrocnemius_femoral_2]
    gastrocnemius_ankle_share: $gastrocnemius_ankle_share
    tibial_tuberosity_m: ["$tibia_scale * $outten_landmarks_m.tibial_tuberosity.anterior",
                          "$tibia_scale * $outten_landmarks_m.tibial_tuberosity.superior",
                          "$side_sign * $tibia_scale * $outten_landmarks_m.tibial_tuberosity.lateral"]
    quadriceps_origin_m: ["$femur_scale * $outten_landmarks_m.quadriceps_origin.anterior",
                          "-$femur_length_m + $femur_scale * $outten_landmarks_m.quadriceps_origin.superior",
                          "$side_sign * $femur_scale * $outten_landmarks_m.quadriceps_origin.lateral"]
    ligament_length_m: $patella.ligament_length_m
    patella_length_m: $patella.length_m
    max_isometric_force_N: $flexor_max_isometric_force_N
    flexors: $flexors
    lateral: [F_TF3, T_TF1, T_TF2, F_H3, T_H1, T_H2, patellofemoral_ml]
  # Medial/lateral split (lowerlimb/compartment_split.hpp): two condylar contacts
  # intercondylar_distance_m apart, symmetric about the contact point (ISB z = side_sign * lateral).
  - type: compartment_split
    axial_force: F_TF2
    ap_torque: T_TF1
    lateral_sign: $side_sign
    reference_ml_m: 0
    medial_ml_m: "-0.5 * $intercondylar_distance_m"
    lateral_ml_m: "0.5 * $intercondylar_distance_m"

# Columns of loads.csv: those of `jointload inverse` (same names, units and signs) without the
# ligament bundles, plus the joint angles and what the reduction chose.
outputs:
  - {column: t, value: time, unit: s, meaning: "trial time (C3D clock: frame n at (n - 1) / rate)"}
  - {column: flexion_deg, value: flexion, unit: deg, meaning: "knee flexion (Grood & Suntay), + flexion"}
  - {column: knee_adduction_deg, value: knee_adduction, unit: deg, meaning: "+ adduction (varus)"}
  - {column: knee_internal_rotation_deg, value: knee_internal_rotation, unit: deg, meaning: "+ internal rotation of the tibia"}
  - {column: hip_flexion_deg, value: hip_flexion, unit: deg}
  - {column: hip_adduction_deg, value: hip_adduction, unit: deg}
  - {column: hip_internal_rotation_deg, value: hip_internal_rotation, unit: deg}
  - {column: contact_ap_mm, value: contact_ap, unit: mm, meaning: "assumed contact point, + anterior of the knee centre (not measured)"}
  - {column: tf_ap_N, value: F_TF1, unit: N, normalise: body_weight, frame: tibia, meaning: "+ posteriorly directed force on the femur by the tibia"}
  - {column: tf_axial_N, value: -F_TF2, unit: N, normalise: body_weight, frame: tibia, meaning: "+ compression along the tibial long axis"}
  - {column: tf_ml_N, value: F_TF3.lateral, unit: N, normalise: body_weight, frame: tibia, meaning: "+ medially directed force on the femur by the tibia"}
  - {column: tf_resultant_N, norm: [F_TF1, F_TF2, F_TF3], unit: N, normalise: body_weight}
  - {column: tf_medial_N, value: tf_medial, unit: N, normalise: body_weight, frame: tibia, meaning: "axial force on the medial condyle (two contacts intercondylar_distance_m apart carry the axial force and the valgus torque)"}
  - {column: tf_lateral_N, value: tf_lateral, unit: N, normalise: body_weight, frame: tibia, meaning: "axial force on the lateral condyle"}
  - {column: tf_lift_off, value: tf_lift_off, meaning: "0 both compressed; 1 the medial contact would pull (lift-off), 2 the lateral, 3 both"}
  - {column: tf_torque_valgus_Nm, value: -T_TF1.lateral, unit: Nm, normalise: body_weight_metre, frame: tibia, meaning: "+ valgus-inducing, on the tibia by the femur"}
  - {column: tf_torque_internal_Nm, value: T_TF2.lateral, unit: Nm, normalise: body_weight_metre, frame: tibia, meaning: "+ internal rotation of the tibia, on the tibia by the femur"}
  - {column: hip_ap_N, value: -F_H1, unit: N, normalise: body_weight, frame: femur, meaning: "+ posterior, pelvis on femur"}
  - {column: hip_si_N, value: -F_H2, unit: N, normalise: body_weight, frame: femur, meaning: "+ downward, pelvis on femur"}
  - {column: hip_ml_N, value: -F_H3.lateral, unit: N, normalise: body_weight, frame: femur, meaning: "+ medial, pelvis on femur"}
  - {column: hip_resultant_N, norm: [F_H1, F_H2, F_H3], unit: N, normalise: body_weight}
  - {column: hip_torque_abduction_Nm, value: -T_H1.lateral, unit: Nm, normalise: body_weight_metre, frame: femur, meaning: "+ abducting the femur"}
  - {column: hip_torque_internal_Nm, value: T_H2.lateral, unit: Nm, normalise: body_weight_metre, frame: femur, meaning: "+ internally rotating the femur"}
  - {column: hip_torque_extension_Nm, value: -T_H3, unit: Nm, normalise: body_weight_metre, frame: femur, meaning: "+ extending the femur"}
  - {column: patellar_ligament_N, value: patellar_ligament, unit: N, normalise: body_weight, meaning: "tension (0 when the flexors carry)"}
  - {column: quadriceps_N, value: quadriceps, unit: N, normalise: body_weight, meaning: "tension"}
  - {column: pf_normal_N, value: patellofemoral_normal, unit: N, normalise: body_weight, meaning: "+ compressive, femur on patella, normal to the patella"}
  - {column: pf_ml_N, value: patellofemoral_ml.lateral, unit: N, normalise: body_weight, frame: tibia, meaning: "+ medially directed force on the femur"}
  - {column: pl_to_quadriceps, value: patella.pl_to_quadriceps, meaning: "F_PL / F_Q (0 when the flexors carry)"}
  - {column: pfn_to_quadriceps, value: patella.pfn_to_quadriceps, meaning: "F_PFn / F_Q (0 when the flexors carry)"}
  - {column: ground_posterior_N, value: ground_posterior, unit: N, normalise: body_weight, frame: tibia, meaning: "ground reaction on the foot"}
  - {column: ground_superior_N, value: ground_superior, unit: N, normalise: body_weight, frame: tibia}
  - {column: ground_lateral_N, value: ground_lateral, unit: N, normalise: body_weight, frame: tibia}
  - {column: hamstrings_N, value: hamstrings, unit: N, normalise: body_weight, meaning: "tension of the four hamstrings together (0 unless they carry)"}
  - {column: gastrocnemius_N, value: gastrocnemius, unit: N, normalise: body_weight, meaning: "tension of both heads together (0 unless they carry)"}
  - {column: gastrocnemius_from_ankle_N, value: gastrocnemius_from_ankle, unit: N, normalise: body_weight, meaning: "part of gastrocnemius_N set by its share of the ankle moment (option gastrocnemius_ankle_share; 0 when off)"}
  - {column: knee_extension_moment_Nm, value: knee_extension_moment, unit: Nm, normalise: body_weight_metre, frame: tibia, meaning: "net moment of the thigh on the shank about the contact point, + extending"}
  - {column: muscle_group, value: muscle_group, meaning: "which carried the knee moment: 1 quadriceps, 2 hamstrings, 3 gastrocnemius"}
  - {column: foot_loaded, value: foot_loaded, meaning: "1 when a force plate carries the foot"}
