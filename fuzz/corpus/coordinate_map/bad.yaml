flexon_deg: {coordinate: knee_angle_r, scale: -1}
femur_pos_x_mm: {value: 1, unit: m}
