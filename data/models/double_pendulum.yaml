# A worked example of the forward side of a model description (model/forward_compile.hpp): a 3-D
# double pendulum, two links on gimbal (spherical) joints under gravity, swinging from a tilted,
# spinning start. It is the system of the engine's independent check against Simbody
# (tests/dynamics/simbody_comparison_test.cpp, built by hand there in tests/dynamics/
# test_models.hpp); tests/model/forward_compile_test.cpp checks that this file gives the same
# trajectory. Illustrative numbers, not a published model. Run it with
#   jointload simulate data/models/double_pendulum.yaml -o out/pendulum
format: jointload-model-1
name: double_pendulum
title: "3-D double pendulum on two gimbal joints"
gravity_m_s2: [0, -9.81, 0]        # ground axes: y up

bodies:                            # each link's origin is its upper pivot; +y along the link, up
  link1:
    mass_kg: 1.2
    mass_centre_m: [0, -0.25, 0]
    inertia_kg_m2:                 # about the mass centre, link axes (products of inertia too)
      - [0.020, 0.001, -0.0005]
      - [0.001, 0.005, 0.0008]
      - [-0.0005, 0.0008, 0.018]
  link2:
    mass_kg: 0.8
    mass_centre_m: [0, -0.2, 0]
    inertia_kg_m2:
      - [0.010, -0.0007, 0.0003]
      - [-0.0007, 0.003, 0.0004]
      - [0.0003, 0.0004, 0.011]

points:
  tip: {body: link2, at_m: [0, -0.4, 0]}

joints:                            # parents first; each joint's point from both bodies' origins
  shoulder:
    type: spherical
    parent: ground
    child: link1
    parent_at_m: [0, 0, 0]         # the pivot at ground's origin
    child_at_m: [0, 0, 0]          # link1's origin
    sequence: BodyXYZ             # body-fixed x-y-z angles (Simbody's Gimbal)
    initial: {angles_rad: [0.4, -0.3, 0.2], rates_rad_s: [1.0, -0.5, 0.8]}
  elbow:
    type: spherical
    parent: link1
    child: link2
    parent_at_m: [0, -0.5, 0]      # link1's lower end
    sequence: BodyXYZ
    initial: {angles_rad: [-0.5, 0.6, 0.1], rates_rad_s: [0.3, 1.2, -0.7]}

simulation:
  integrator: newmark              # trapezoidal: no numerical damping, energy kept to O(dt^2)
  dt_s: 0.001
  duration_s: 2
