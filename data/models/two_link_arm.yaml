# A worked example of a model description (format: model/description.hpp): an upper arm and a
# forearm swinging under gravity with a load in the hand, and the reactions at the shoulder and the
# elbow that the prescribed motion needs. Solve it with
#   jointload kane data/models/two_link_arm.yaml data/motions/two_link_arm_swing.csv -o out
# Illustrative numbers (roughly an adult arm), not a published model.
format: jointload-model-1
name: two_link_arm
title: "Two-link arm: shoulder and elbow reactions of a prescribed swing"
gravity_m_s2: [0, -9.81, 0]        # ground axes: N1 forward, N2 up, N3 to the right

bodies:                            # axes: +2 along the segment towards the proximal joint
  upper_arm:
    mass_kg: 2.0
    mass_centre_m: [0, -0.15, 0]   # from its origin, the shoulder
    inertia_kg_m2: [0.015, 0.002, 0.015]
  forearm:
    mass_kg: 1.2
    mass_centre_m: [0, -0.12, 0]   # from its origin, the elbow
    inertia_kg_m2: [0.006, 0.001, 0.006]

points:
  shoulder: {body: upper_arm, at_m: [0, 0, 0]}
  elbow: {body: forearm, at_m: [0, 0, 0]}
  hand: {body: forearm, at_m: [0, -0.25, 0]}

# Six auxiliary speeds per body (every virtual motion), one per unknown.
speeds:
  - {name: U1, rotate: [upper_arm], about: N1, through: shoulder}
  - {name: U2, rotate: [upper_arm], about: N2, through: shoulder}
  - {name: U3, rotate: [upper_arm], about: N3, through: shoulder}
  - {name: U4, translate: [upper_arm], along: N1}
  - {name: U5, translate: [upper_arm], along: N2}
  - {name: U6, translate: [upper_arm], along: N3}
  - {name: U7, rotate: [forearm], about: N1, through: elbow}
  - {name: U8, rotate: [forearm], about: N2, through: elbow}
  - {name: U9, rotate: [forearm], about: N3, through: elbow}
  - {name: U10, translate: [forearm], along: N1}
  - {name: U11, translate: [forearm], along: N2}
  - {name: U12, translate: [forearm], along: N3}

unknowns:
  - {name: F_shoulder1, force: upper_arm, at: shoulder, along: N1, meaning: "trunk on upper arm"}
  - {name: F_shoulder2, force: upper_arm, at: shoulder, along: N2, meaning: "trunk on upper arm"}
  - {name: F_shoulder3, force: upper_arm, at: shoulder, along: N3, meaning: "trunk on upper arm"}
  - {name: T_shoulder1, torque: upper_arm, about: N1, meaning: "trunk on upper arm"}
  - {name: T_shoulder2, torque: upper_arm, about: N2, meaning: "trunk on upper arm"}
  - {name: T_shoulder3, torque: upper_arm, about: N3, meaning: "trunk on upper arm"}
  - {name: F_elbow1, force: forearm, reaction_on: upper_arm, at: elbow, along: N1}
  - {name: F_elbow2, force: forearm, reaction_on: upper_arm, at: elbow, along: N2}
  - {name: F_elbow3, force: forearm, reaction_on: upper_arm, at: elbow, along: N3}
  - {name: T_elbow1, torque: forearm, reaction_on: upper_arm, about: N1}
  - {name: T_elbow2, torque: forearm, reaction_on: upper_arm, about: N2}
  - {name: T_elbow3, torque: forearm, reaction_on: upper_arm, about: N3}

known_loads:   # columns hand_load_x_N, hand_load_y_N, hand_load_z_N of the motion table
  - {name: hand_load, force: forearm, at: hand, input: hand_load}

motion: {type: motion_table, orientation: BodyXYZ, cutoff_hz: 2}

outputs:
  - {column: time_s, value: time, unit: s}
  - {column: shoulder_x_N, value: F_shoulder1, unit: N, frame: ground, meaning: "trunk on upper arm, + forward"}
  - {column: shoulder_y_N, value: F_shoulder2, unit: N, frame: ground, meaning: "trunk on upper arm, + up"}
  - {column: shoulder_z_N, value: F_shoulder3, unit: N, frame: ground, meaning: "trunk on upper arm, + right"}
  - {column: shoulder_torque_z_Nm, value: T_shoulder3, unit: Nm, frame: ground, meaning: "trunk on upper arm, + swings the arm forward"}
  - {column: elbow_x_N, value: F_elbow1, unit: N, frame: ground, meaning: "upper arm on forearm"}
  - {column: elbow_y_N, value: F_elbow2, unit: N, frame: ground, meaning: "upper arm on forearm"}
  - {column: elbow_z_N, value: F_elbow3, unit: N, frame: ground, meaning: "upper arm on forearm"}
  - {column: elbow_torque_z_Nm, value: T_elbow3, unit: Nm, frame: ground, meaning: "upper arm on forearm"}

# Forward side (model/forward_compile.hpp; `jointload kane` leaves it alone): the arm released
# from 40 deg forward, elbow straight, swinging as a double pendulum with the hand load, by
#   jointload simulate data/models/two_link_arm.yaml -o out/arm_swing
joints:
  shoulder: {type: revolute, parent: ground, child: upper_arm, axis: [0, 0, 1],
             initial: {angle_deg: 40}}
  elbow: {type: revolute, parent: upper_arm, child: forearm, parent_at_m: [0, -0.30, 0],
          axis: [0, 0, 1]}
applied_loads:
  - {name: hand_load, force: forearm, at: hand, value_N: [0, -20, 0]}
simulation: {integrator: newmark, dt_s: 0.001, duration_s: 2}
