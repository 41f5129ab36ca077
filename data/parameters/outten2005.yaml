# Default parameters of the lower-limb inverse model: Outten (2005), Appendices A-C and chapter 2.
# A user parameter file (`--parameters` or a subject's `parameters:`) is deep-merged over this one:
# maps merge key by key, anything else (numbers, lists) replaces the default. So
#   ligaments: {ACL_anteromedial: {stiffness_N: 0}}
# changes one number and keeps everything else.
#
# Frames (lowerlimb/conventions.hpp): canonical model frame of a LEFT knee FACING LEFT,
# +x posterior, +y superior, +z lateral (Table A.2). Femoral points are in femur axes from the
# femoral knee joint centre (KJC); tibial points in tibia axes from the tibial KJC. Metres.
#
# Inconsistencies of the thesis and how they are resolved here:
#  - Table C.2 has +Z MEDIAL (it converts C.1 as Z = -X) while Table A.2 says +z lateral. C.1's X
#    is lateral (the LCL has +X), so the attachments below are C.1 mirrored onto A.2's frame:
#    femoral (x, y, z) = (-Y, Z, X) / 100 from the femoral KJC (C.1's femoral origin);
#    tibial   (x, y, z) = (-Y, Z - 22.5, X) / 100 from the tibial KJC.
#  - Centroid offsets: A.2 puts the component centroids 3 cm from the KJC, C.2 says 4 cm (femur)
#    and 5 cm (tibia). The 3 cm of A.2 locate the registration reference points
#    (component_centroid below). The ligament attachments are stored from the KJC, undoing C.2's
#    own offsets, so they sit exactly where Outten put them anatomically: C.2's tibial
#    Y = Z - 17.5 from a centroid 5 cm below the KJC is Z - 22.5 from the KJC (the femoral
#    Y = Z - 4 from a centroid 4 cm above the KJC is Z). C.1 calls its tibial origin the "tibial
#    centre of mass", but placing it at the 0.159 m mass centre of Table A.4 would put every
#    tibial insertion above its femoral origin (the ACL 5 cm above the joint centre): rejected.
#    So the 4/5 cm of C.2 never enter the model: they only undo C.2's own conversion.

gravity_m_s2: 9.81

# Segment masses (Table A.3: 0.11 and 0.047 of 77.12 kg), mass centres on the line from the KJC
# to the femoral head centre (thigh) and to the malleoli midpoint (shank) at the distances of
# Table A.4, central inertia from the frustum of Table B.1 (Hanavan; computed in
# lowerlimb/segment_inertia.cpp). Principal axes along the bone axes.
thigh:
  mass_kg: 8.4832
  mass_centre_from_knee_m: 0.186
  frustum: {proximal_circumference_m: 0.6096, distal_circumference_m: 0.4064, length_m: 0.4191}
shank:
  mass_kg: 3.62464
  mass_centre_from_knee_m: 0.159
  frustum: {proximal_circumference_m: 0.3556, distal_circumference_m: 0.2667, length_m: 0.4572}

femur_landmarks_m:           # Table A.2, left columns (origin: femoral KJC)
  hip_centre: [-0.023, 0.465, 0.0]            # femoral head centre: hip force and torque act here
  greater_trochanter: [-0.023, 0.435, 0.082]
  medial_epicondyle: [0.008, 0.032, -0.043]
  lateral_epicondyle: [-0.003, 0.026, 0.054]
  quadriceps_origin: [-0.04, 0.288, 0.042]    # vastus intermedius: the quadriceps pulls the femur here
  component_centroid: [0.0, 0.03, 0.0]        # femoral reference point of the registration
tibia_landmarks_m:           # Table A.2, left columns (origin: tibial KJC)
  tibial_tuberosity: [-0.035, -0.048, 0.004]  # patellar ligament insertion
  ankle_centre: [0.017, -0.386, -0.023]       # TG: the ground reaction acts here (distal tibia)
  medial_malleolus: [0.013, -0.37, -0.048]
  lateral_malleolus: [0.025, -0.391, 0.005]
  malleoli_midpoint: [0.019, -0.3805, -0.0215]
  component_centroid: [0.0, -0.03, 0.0]       # tibial reference point of the registration
  plateau_midpoint: [0.0, 0.0, 0.0]           # AP contact origin (Outten: plateau midpoint)

contact_ml_m: 0.0            # ML position (+ lateral) of the mean contact on the plateau
# Medial/lateral split (lowerlimb/compartment_split.hpp): without the registration's
# contact_medial_ml_mm / contact_lateral_ml_mm, two contacts this far apart, symmetric about the
# plateau midpoint. 40 mm is a choice (the thesis has one contact); the gait-lab model uses the same.
intercondylar_distance_m: 0.04

patella:                     # Outten 2.2.8-2.2.11
  ligament_length_m: 0.0645  # patellar ligament, inextensible (Clement et al. 1989)
  length_m: 0.05             # apex to base; PF forces act at its midpoint

# theta_Q = (at_t0 + per_unit_t * t) deg, the quadriceps line from the femoral long axis in the
# femur's sagittal plane, tilted posteriorly at its proximal end (eq. 2.2.11: 3 deg to 0.5 deg).
quadriceps_angle_deg: {at_t0: 3.0, per_unit_t: -2.5}

# Ground reaction on the distal tibia, N, polynomials in t in [0, 1], coefficients c0 first
# (eq. 2.2.5-2.2.7), ground axes of the canonical frame: + posterior, + superior, + lateral.
# Measured on a right leg, + lateral; the mirror maps it onto any leg (Outten's "reverse F_GT-3
# for a left leg" is the same statement in image axes).
ground_reaction_N:
  posterior: [5.1099, 157.32, -1845.7, 8940.2, -19198, 18545, -6573.7]
  superior: [344.25, 2090.2, -25416, 96422, -163569, 130236, -39628]
  lateral: [-39.167, -140.13, 1443.6, -4443.1, 6433.7, -4539.1, 1256]

# Eight bundles (Tables C.1, C.3). F = k eps^2 for eps > 0, else 0; eps = (L - L0) / L0 with
# L0 = L(full extension) / extension_ratio, L(full extension) the subject's length at t = 0.
# cruciate: true bundles are removed when the subject lacks that cruciate.
ligaments:
  MCL_anterior: {femoral_m: [0.001, 0.02625, -0.03475], tibial_m: [-0.004, -0.05375, -0.02], extension_ratio: 0.94, stiffness_N: 2750, cruciate: none}
  MCL_oblique: {femoral_m: [0.008, 0.02425, -0.03475], tibial_m: [0.03, -0.02575, -0.035], extension_ratio: 1.031, stiffness_N: 2750, cruciate: none}
  MCL_deep: {femoral_m: [0.005, 0.02125, -0.03475], tibial_m: [0.0, -0.02575, -0.035], extension_ratio: 1.049, stiffness_N: 1000, cruciate: none}
  LCL: {femoral_m: [0.015, 0.02125, 0.03525], tibial_m: [0.025, -0.04875, 0.045], extension_ratio: 1.05, stiffness_N: 2000, cruciate: none}
  ACL_anteromedial: {femoral_m: [0.0156, 0.02125, 0.00725], tibial_m: [-0.005, -0.01375, -0.007], extension_ratio: 1.0, stiffness_N: 5000, cruciate: acl}
  ACL_posterolateral: {femoral_m: [0.0203, 0.01955, 0.00725], tibial_m: [-0.002, -0.01275, 0.002], extension_ratio: 1.051, stiffness_N: 5000, cruciate: acl}
  PCL_anterolateral: {femoral_m: [0.0112, 0.01405, -0.00475], tibial_m: [0.03, -0.01875, 0.005], extension_ratio: 1.004, stiffness_N: 9000, cruciate: pcl}
  PCL_posteromedial: {femoral_m: [0.0232, 0.01565, -0.00475], tibial_m: [0.03, -0.01875, -0.005], extension_ratio: 1.05, stiffness_N: 9000, cruciate: pcl}
