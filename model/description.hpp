#pragma once
// The model description format (YAML), compiled by model::compile_model (model/compile.hpp) into
// a kane::Model plus the per-frame physics it names. One file per model; data/models/ holds the
// bundled ones (outten2005_knee.yaml is Outten's knee, two_link_arm.yaml a small worked
// example). Units SI; angles in radians unless a key says _deg. Every key below is checked: an
// unknown or misspelt key is an error naming the closest valid one.
//
//   format: jointload-model-1
//   name: outten2005_knee              # identifier (report titles, file names)
//   title: "Outten (2005) ..."        # one line
//   parameters: ../parameters/outten2005.yaml   # optional default parameter set; values below
//                                     # may refer to it ("$thigh.mass_kg"), and a run may layer a
//                                     # user parameter file over it (subject `parameters:`)
//   gravity_m_s2: [0, "-$gravity_m_s2", 0]      # ground axes; default [0, 0, 0]
//   reference_time: 0                 # instant of the reference pose (ligament lengths)
//
//   bodies:                           # moving rigid bodies, in order; ground is implicit
//     tibia:
//       mass_kg: 3.62
//       # the body's origin: the point positions below are measured from (its axes are the body
//       # axes). The mass centre from the origin, given, or on a line from the origin:
//       mass_centre_m: [0, -0.159, 0]             # or {along: VECTOR, distance_m: SCALAR}
//       inertia_kg_m2: [Ixx, Iyy, Izz]             # principal (body axes), or a 3x3 list of rows,
//                                                  # or {frustum: {proximal_circumference_m,
//                                                  #  distal_circumference_m, length_m}} (Hanavan)
//   points:                           # named points fixed in a body (or ground), from its origin
//     ankle_centre: {body: tibia, at_m: [0, -0.38, 0]}
//
//   speeds:                           # generalized speeds by the motion they give (kane/kane.hpp)
//     - {name: U1, rotate: [tibia], about: N1, through: ankle_centre}
//     - {name: U7, translate: [tibia, femur], along: N1}
//   # axes: N1 N2 N3 (ground), BODY.1 BODY.2 BODY.3 (turn with the body), a leading '-' reverses;
//   # or [x, y, z] in ground axes.
//
//   unknowns:                         # sought loads: unit direction x unknown scalar
//     - {name: F_H1, force: femur, at: hip_centre, along: N1}       # on femur (from ground)
//     - {name: F_TF1, force: tibia, reaction_on: femur, at: contact, along: tibia.1}
//     - {name: T_TF1, torque: tibia, reaction_on: femur, about: tibia.1}
//   known_loads:                      # value set every frame from an input quantity
//     - {name: ground_reaction, force: tibia, at: ankle_centre, input: ground_reaction,
//        frame: ground}               # components of the input in this frame (default ground)
//   dependent_loads:                  # unit direction x (known + sum c_k x_k), set by an element
//     - {name: quadriceps, force: femur, at: quadriceps_origin, along: -femur.2}
//
//   ligaments:                        # straight-line bundles between two bodies
//     bundles: $ligaments             # a map NAME: {..} (here from the parameters)
//     attachments: {femoral_m: femur, tibial_m: tibia}  # bundle key -> body (from its origin)
//     law: quadratic                  # F = k eps^2 (Outten eq. 2.2.12); engin: F = k (L - L0)^2;
//                                     # blankevoort: toe region to 2 eps_l, then linear, k = alpha
//                                     L0 # (forces/ligament_law.hpp)
//     stiffness: stiffness_N          # bundle key of k (N; engin N/m^2; blankevoort alpha N/m)
//     toe_strain: 0.03                # blankevoort's eps_l (default 0.03; 0 = linear)
//     damping_N_s_per_m: 0            # damping on the lengthening rate (default 0)
//     reference_length_ratio: extension_ratio   # L0 = L(reference pose) / ratio; or
//     # reference_length_m: length_m  # bundle key of L0 itself
//     group: cruciate                 # bundle key of a group name (CompileOptions can exclude)
//   # The tension acts on the second body at its attachment, towards the first attachment, and
//   # oppositely on the first. Quantities NAME.length, NAME.strain, NAME.force per bundle.
//
//   motion: {type: TYPE, ...}         # the element that sets every body's motion each frame
//   elements:                         # further per-frame physics, in order
//     - {type: TYPE, ...}             # types are registered by the model's library (lowerlimb)
//
//   outputs:                          # the columns of a run, in order
//     - {column: tf_axial_N, value: -F_TF2, unit: N, normalise: body_weight, frame: tibia,
//        meaning: "+ compression along the tibial long axis"}
//     - {column: tf_resultant_N, norm: [F_TF1, F_TF2, F_TF3], unit: N, normalise: body_weight}
//     - {per_ligament: [{suffix: _strain, value: strain}, {suffix: _N, value: force, unit: N,
//        normalise: body_weight}]}
//   # value: a quantity, '-' in front reverses it; unit converts from SI by the quantity's
//   # dimension (deg from rad, mm from m; N, Nm, m, s, '' as is); normalise: body_weight (a *_bw
//   # copy) or body_weight_metre (*_bwm).
//
// The forward side (joints with initial states, springs, coordinate springs, applied loads as
// functions of time, constraints, integrator settings) is read by model::compile_forward_model
// into a dynamics::ForwardModel for `jointload simulate`; its sections are listed in
// model/forward_compile.hpp. One file may carry both sides: each compiler leaves the other's
// top-level sections alone (model/compile.hpp: kInverseOnlySections, kForwardOnlySections).
//
// Quantities a description can name: `time`; every unknown by its name; every dependent load's
// magnitude by its name; every input (vector: NAME.1..3); per ligament bundle NAME.length,
// NAME.strain, NAME.force; and what elements add (their headers list them).
