# Engin & Moeinzadeh (1982) 2-D forward dynamic knee model, JNTMDL's data (report pp. 95-110 and
# Appendix C). SI units: m, kg, N, s. Frames, signs and labels: lowerlimb/forward_knee_model.hpp.
model:
  # Femoral profile y = f1(x) (eq. 86, listing's digits), coefficients of x^0, x^1, ...
  femur_profile: [0.04014018, -0.24762106, -6.8891856, -270.4456, -8589.9421]
  # Tibial profile y' = f2(x'). x'^2 coefficient: JNTMDL's 1.0973446, the only value that gives
  # the report's own start pose (p. 108); eq. 87 prints 1.073446 (`jointload forward
  # --printed-profile` uses it).
  tibia_profile: [0.21337303, -0.045605137, 1.0973446]
  tibia_mass_kg: 3.1479
  tibia_inertia_kgm2: 4.93719e-2      # about the centre of mass
  # Tension-only springs |F| = k (L - l)^2, l = length at t = 0 (Table 8 stiffness, 1 N/mm^2 =
  # 1e6 N/m^2). Attachments: Table 10 pairs; the AC/PC NAMES follow JNTMDL's output columns, which
  # running the model confirms (AC lengthens and PC shortens as the knee extends).
  # Cruciate stiffness: table10_labels gives Table 8's values by Table 10's labels, i.e. the
  # lengthening spring (AC here, tibia (0.025, 0.208)) 35 N/mm^2 and the shortening one (PC) 30;
  # it reproduces the report's legible turning times within 1 % (Figs 49, 50, 52).
  # listing_labels: AC 30, PC 35 (the earlier default; turning times 1-12 % late). Omit the key
  # to give AC and PC their own stiffness_N_per_m2 like MC and LC.
  cruciate_stiffness: table10_labels
  ligaments:
    MC: {tibia: [0.008, 0.163], femur: [-0.023, 0.014], stiffness_N_per_m2: 15.0e6}
    LC: {tibia: [0.025, 0.178], femur: [-0.025, 0.019], stiffness_N_per_m2: 15.0e6}
    AC: {tibia: [0.025, 0.208], femur: [-0.032, 0.024]}
    PC: {tibia: [-0.005, 0.213], femur: [-0.023, 0.019]}
initial_contact:
  femur_x_m: -0.042                   # xc
  tibia_x_m: 0.025                    # x'c
load:
  shape: rect                         # rect | sine (eq. 107 | 108)
  amplitude_N: 20.0
  duration_s: 0.15                    # Figs 53 and 55: rectangular, 20 N, 0.15 s
  moment_Nm: 0.0
# bilateral (the report) | unilateral (stop when N < 0) | separating (when N would go below 0
# the tibia flies free under its ligaments and the load, and re-contacts by `impact`)
contact: bilateral
impact:                               # re-contact of contact: separating (forward_impact.hpp)
  law: restitution                    # restitution (constant e) | hunt_crossley (e from alpha v)
  restitution: 0.0                    # Newton's e in [0, 1]; 0 = plastic, contact closes again
  hunt_crossley_alpha_s_per_m: 0.0    # hunt_crossley: alpha, s/m
  capture_speed_m_per_s: 1.0e-3       # slower approaches are plastic (ends a rebound sequence)
solver:
  # newmark: the report's trapezoidal rule (eq. 49-50), no numerical damping | generalized_alpha
  # (with rho_infinity in [0, 1]: 1 = newmark, lower damps the highest modes, e.g. the
  # step-to-step oscillation of the contact force) | hht (with hht_alpha in [0, 1/3])
  integrator: newmark
  rho_infinity: 0.8                   # generalized_alpha only
  dt_s: 1.0e-4
  tolerance: 1.0e-4                   # relative increment, 0.01 %
  residual_tolerance: 1.0e-6
  max_iterations: 100
  max_halvings: 6
stop:
  rule: turning_point                 # turning_point | end_time
  turning_point_after_s: 0.05
  end_time_s: 2.0                     # end_time: the end; turning_point: a cap
  # Also stop at 6 deg hyperextension: the report "allowed up to 6 deg of hyperextension" (p. 118);
  # with it the rectangular 0.15 s runs end at 0.144, 0.121, 0.106 s for 100, 140, 180 N, the
  # times printed in Fig. 52(a). null: run on to the turning point.
  hyperextension_limit_deg: 6.0
