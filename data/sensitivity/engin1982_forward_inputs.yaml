# Input distributions of the bundled forward-model sensitivity study (`jointload study
# forward-sensitivity`, studies/forward_sensitivity_study.hpp says how each name and unit perturbs
# the case), for Engin & Moeinzadeh's 2-D knee (data/forward/default_case.yaml). The report
# (p. 133) asks for the sensitivity to "initial strain of the ligaments and their attachment sites"
# but gives no spread: every number here is a CHOICE, not a measurement:
#   attachments: 2 mm sd on each coordinate of every tibial insertion (x', y') and femoral origin
#     (x, y) (registration of insertion footprints on imaging is reported at 2-3 mm);
#   initial strain: uniform on 0..4 % for every ligament (the report's runs have 0; reference
#     strains of knee ligament models span about -5..+8 %; negative values would leave a ligament
#     slack at the start, whose equilibrium is then not unique in the 2-D model);
#   stiffness: 20 % sd, truncated at -50 / +50 %.
# Format (stats/input_distributions.hpp): a list of {name, units, distribution: normal (mean, sd)
# | truncated_normal (mean, sd, low, high) | uniform (low, high) | lognormal (mean, sd)}.
inputs:
  - {name: model.ligaments.MC.tibia.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.MC.tibia.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.MC.femur.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.MC.femur.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.LC.tibia.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.LC.tibia.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.LC.femur.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.LC.femur.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.AC.tibia.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.AC.tibia.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.AC.femur.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.AC.femur.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.PC.tibia.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.PC.tibia.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.PC.femur.0, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.PC.femur.1, units: mm, distribution: normal, mean: 0, sd: 2}
  - {name: model.ligaments.MC.initial_strain, units: percent, distribution: uniform, low: 0, high: 4}
  - {name: model.ligaments.LC.initial_strain, units: percent, distribution: uniform, low: 0, high: 4}
  - {name: model.ligaments.AC.initial_strain, units: percent, distribution: uniform, low: 0, high: 4}
  - {name: model.ligaments.PC.initial_strain, units: percent, distribution: uniform, low: 0, high: 4}
  - {name: model.ligaments.MC.stiffness_N_per_m2, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: model.ligaments.LC.stiffness_N_per_m2, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: model.ligaments.AC.stiffness_N_per_m2, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
  - {name: model.ligaments.PC.stiffness_N_per_m2, units: percent, distribution: truncated_normal, mean: 0, sd: 20, low: -50, high: 50}
