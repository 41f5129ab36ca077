# Engin's 3-D knee (default case, data/forward3d/default_case.yaml) with unilateral contact and a
# varus torque pulse: the lateral condyle lifts off at once and the tibia pivots on the medial
# condyle (jointload forward3d data/forward3d/lift_off_case.yaml). Frames: lowerlimb/forward_knee3d_model.hpp.
model:
  # Tables 4-5 knee surface fits y = f(x, z) (cm), femur_medial/lateral and tibia_medial/lateral.
  # Paths: absolute, beside this file, or in the bundled data folder.
  surfaces: surfaces/engin1982_surfaces_3d.csv
  # Outten 2005 Table C.1 bundles (cm) with Abdel-Rahman & Hefzy's extension ratios and Li et al.'s
  # stiffness (F = k eps^2), registered onto the surfaces' frames (forward_knee3d_engin.hpp).
  ligaments: forward3d/outten2005_ligaments.csv
  # start_pose: zero strain at t = 0 (Engin's rule, as the 2-D model) | extension_ratio: Outten's
  # L0 = L(full extension) / ratio (bundles pre-strained at the start: not a rest state)
  ligament_reference: start_pose
  knee_centre_above_joint_line_m: 0.01   # Outten's knee joint centre above the contacts' midpoint
  reference_tibia_x_m: 0.0               # full extension: tibial centre of mass on the femoral axis
  patch_half_width_m: 0.04               # where the fits are trusted (run stops outside)
  tibia_mass_kg: 3.1479                  # Engin
  tibia_transverse_inertia_kgm2: 4.93719e-2  # Engin's Iz, about x' and z'
  tibia_axial_inertia_kgm2: 3.99e-3      # Hanavan frustum, Outten Table B.1 shank, Engin's mass
start:
  flexion_deg: 10.0
  internal_rotation_deg: 0.0
  tibia_z_m: 0.005                       # tibial centre of mass, medial-lateral (+ medial)
  tibia_contact_x_m: -0.01               # mean x' of the two tibial contacts (+ posterior)
load:                                    # follower loads in tibia axes, through the centre of mass
  shape: rect                            # rect | sine (report eq. 107 | 108)
  duration_s: 0.15
  anterior_N: 20.0                       # along -x' (extends the knee, as the 2-D pulse)
  varus_Nm: 2.0                          # about +x': lifts the lateral condyle off
  internal_rotation_Nm: 0.0              # about +y'
# bilateral (the report's contact) | unilateral (a condyle lifts off when its force would pull,
# flies free and re-contacts with a plastic impact)
contact: unilateral
solver:
  integrator: generalized_alpha          # damps the multiplier mode the event steps excite
  rho_infinity: 0.8
  dt_s: 1.0e-4
  tolerance: 1.0e-4                      # relative increment, 0.01 % (the report's)
  residual_tolerance: 1.0e-6
  max_iterations: 100
  max_halvings: 6
stop:
  # turning_point: once t >= turning_point_after_s and the flexion moves back | end_time.
  # With these surfaces an extending pulse reaches hyperextension before the ligaments arrest it,
  # and the contact solution folds there (README): the default ends with the pulse.
  rule: end_time
  turning_point_after_s: 0.05
  end_time_s: 0.15
