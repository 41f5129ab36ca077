# Parameters of the gait-lab knee model (../models/mocap_knee.yaml). Every run of `jointload mocap`
# layers the subject's own values over the first block (generated from the trial: de Leva masses,
# mass centres and inertias scaled to the subject's mass and to the segment lengths between the
# estimated joint centres; the side; gravity along the lab's vertical axis); the values here are
# those of a generic 75 kg right leg and only serve as documentation and defaults.
#
# Frames: ISB anatomical axes of every segment (kinematics_input/anatomical_frames.hpp): x
# anterior, y superior, z to the subject's RIGHT on both legs. Femur origin: hip centre; tibia
# origin: knee centre. Metres, kilograms, newtons.

# --- generated per run (lowerlimb/mocap_run.cpp) -------------------------------------------------
side_sign: 1                      # +1 right leg (z lateral), -1 left leg (z medial)
gravity_m_s2: [0, 0, -9.80665]    # lab axes
femur_length_m: 0.4222            # hip centre - knee centre (de Leva's mean male thigh)
tibia_length_m: 0.434             # knee centre - ankle centre
femur_scale: 0.9068               # femur_length_m / Outten's 0.4656 m (Table A.2 hip centre)
tibia_scale: 1.1194               # tibia_length_m / Outten's 0.3877 m (Table A.2 ankle centre)
thigh:                            # de Leva (1996) Table 4, male, 75 kg
  mass_kg: 10.62
  mass_centre_from_proximal_m: 0.1729
  inertia_kg_m2: {x: 0.2052, y: 0.0420, z: 0.2052}   # about the anatomical axes
shank:
  mass_kg: 3.2475
  mass_centre_from_proximal_m: 0.1935
  inertia_kg_m2: {x: 0.0398, y: 0.0065, z: 0.0380}

# --- fixed --------------------------------------------------------------------------------------
# Landmarks of Outten (2005) Table A.2 (from each bone's knee joint centre; left knee, +x
# posterior, +z lateral) re-expressed in ISB axes (x_ISB = -x, z_ISB = side_sign * z) and scaled by
# the subject's bone length over Outten's; the femoral ones are then taken from the hip centre.
outten_landmarks_m:
  tibial_tuberosity: {anterior: 0.035, superior: -0.048, lateral: 0.004}
  quadriceps_origin: {anterior: 0.04, superior: 0.288, lateral: 0.042}
# Tibiofemoral contact: on the tibial long axis this far below the knee centre (the knee centre
# lies on the SARA flexion axis, i.e. at the femoral condyles' centres; 2 cm is a typical condylar
# radius of a TKA femoral component; scaled by tibia_scale). A choice: only the torques move with it.
contact_below_knee_centre_m: 0.02
# Medial/lateral split of the axial force: two condylar contacts this far apart (medio-lateral),
# symmetric about the contact point. A choice: 40 mm is a typical distance between the condylar
# contact centres of a TKA tibial insert (not measured for JW).
intercondylar_distance_m: 0.04
patella:                          # Outten 2.2.8-2.2.11 (unscaled)
  ligament_length_m: 0.0645       # Clement et al. 1989
  length_m: 0.05
# Maximum isometric forces of gait2392 (Delp et al. 1990, OpenSim gait2392_thelen2003muscle.osim):
# the flexor group's tension is shared in proportion to them (equal activation).
flexor_max_isometric_force_N:
  semimembranosus: 1288
  semitendinosus: 410
  biceps_femoris_long: 896
  biceps_femoris_short: 804
  gastrocnemius_medial: 1558
  gastrocnemius_lateral: 683
# Which flexors carry a flexing knee moment: morrison (gastrocnemius when the ankle's net moment
# plantarflexes in stance, else hamstrings) | hamstrings | gastrocnemius.
flexors: morrison
# Option beyond Morrison's single group (0 = off, the default): in stance, when the ankle moment
# plantarflexes, the gastrocnemius carries this share of it (on its gait2392 lines, moment arm
# about the ankle centre from its line), as a known load; the rest of the knee moment then picks
# quadriceps or hamstrings by its sign. 0.387 = gastrocnemius / (gastrocnemius + soleus) by
# gait2392 maximum isometric force (1558 + 683) / (1558 + 683 + 3549).
gastrocnemius_ankle_share: 0
