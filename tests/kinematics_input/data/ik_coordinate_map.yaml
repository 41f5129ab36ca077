# Coordinate map for ik_knee_bend.mot (a synthetic test fixture, see its header): OpenSim
# coordinates -> registration columns (kinematics_input/coordinate_map.hpp).
flexion_deg: {coordinate: knee_angle_r, scale: -1}  # gait2392 counts knee flexion negative
femur_rot_2_deg: {coordinate: knee_rotation_r}
femur_rot_1_deg: {coordinate: knee_adduction_r, scale: -1}
femur_pos_x_mm: {coordinate: knee_tx_r}  # metres by default for *_mm columns
femur_pos_y_mm: {coordinate: knee_ty_r, unit: m}
femur_pos_z_mm: {coordinate: knee_tz_r, unit: m}
tibia_rot_n1_deg: {value: 0}
tibia_rot_n2_deg: {value: 0}
tibia_rot_n3_deg: {value: 1}
contact_medial_ap_mm: {value: 2}
contact_lateral_ap_mm: {value: 3.5}
patellar_ligament_angle_deg: {value: 0.1}
