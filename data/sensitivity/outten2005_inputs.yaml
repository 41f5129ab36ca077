# Input distributions of the bundled Monte Carlo sensitivity study (`jointload study sensitivity`,
# studies/sensitivity_study.hpp says how each name and unit perturbs the model). Every number here
# is a CHOICE, not a measurement: the thesis takes its attachments and stiffnesses from single
# population studies and gives no uncertainty. Spreads chosen:
#   attachments: 2 mm sd per AP and SI coordinate (registration of insertion footprints on
#     imaging is reported at 2-3 mm);
#   stiffnesses: 20 % sd, truncated at -50 / +50 %;
#   reference strains (extension_ratio): 2 percentage points sd;
#   contact positions: 2 mm sd AP (each compartment), 3 mm sd ML spacing, 2 mm ML offset;
#   patellar ligament angle and patellar tilt: 3 deg sd (van Eijden 1985 scatter);
#   segment masses 10 % sd, mass centres 10 mm sd, patellar ligament length 3 mm sd, quadriceps
#   line 1 deg sd.
# Format (stats/input_distributions.hpp): a list of {name, units, distribution: normal (mean, sd)
# | truncated_normal (mean, sd, low, high) | uniform (low, high) | lognormal (mean, sd)}.
# A NAME is a registration column (patella_tilt_deg, contact_medial_ap_mm ...: the sample is added
# to that channel at every flexion, units deg or mm as the column) or a parameter path of
# data/parameters/outten2005.yaml (keys joined by '.', a trailing list index:
# ligaments.LCL.femoral_m.0). UNITS say how the sample x acts on a parameter: mm adds x / 1000 to a
# metre value; percent multiplies by 1 + x / 100, except on extension_ratio, where it adds x
# percentage points of reference strain; deg (or the parameter's own unit) adds x.
inputs:
  - {name: ligaments.MCL_anterior.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_anterior.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_anterior.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_anterior.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_oblique.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_oblique.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_oblique.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_oblique.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_deep.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_deep.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_deep.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_deep.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.LCL.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.LCL.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.LCL.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.LCL.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_anteromedial.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_anteromedial.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_anteromedial.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_anteromedial.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_posterolateral.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_posterolateral.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_posterolateral.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_posterolateral.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_anterolateral.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_anterolateral.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_anterolateral.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_anterolateral.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_posteromedial.femoral_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_posteromedial.femoral_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_posteromedial.tibial_m.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_posteromedial.tibial_m.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_anterior.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.MCL_oblique.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.MCL_deep.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.LCL.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.ACL_anteromedial.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.ACL_posterolateral.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.PCL_anterolateral.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.PCL_posteromedial.stiffness_N, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: ligaments.MCL_anterior.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_oblique.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.MCL_deep.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.LCL.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_anteromedial.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.ACL_posterolateral.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_anterolateral.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: ligaments.PCL_posteromedial.extension_ratio, units: percent, distribution: normal, mean: 0, sd: 2}
  - {name: contact_medial_ap_mm, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: contact_lateral_ap_mm, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: intercondylar_distance_m, units: mm, distribution: normal, mean: 0, sd: 3}
  - {name: contact_ml_m, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: patellar_ligament_angle_deg, units: deg, distribution: normal, mean: 0, sd: 3}
  - {name: patella_tilt_deg, units: deg, distribution: normal, mean: 0, sd: 3}
  - {name: thigh.mass_kg, units: percent, distribution: normal, mean: 0, sd: 10}
  - {name: shank.mass_kg, units: percent, distribution: normal, mean: 0, sd: 10}
  - {name: thigh.mass_centre_from_knee_m, units: mm, distribution: normal, mean: 0, sd: 10}
  - {name: shank.mass_centre_from_knee_m, units: mm, distribution: normal, mean: 0, sd: 10}
  - {name: patella.ligament_length_m, units: mm, distribution: normal, mean: 0, sd: 3}
  - {name: quadriceps_angle_deg.at_t0, units: deg, distribution: normal, mean: 0, sd: 1}
