# Outten (2005) 2.2.1 / 3.2: 7 normal knees (images every 15 deg) vs 7 Sigma PS TKA knees (every
# 30 deg), deep knee bend analysed from full extension to 90 deg. The subjects are RECONSTRUCTIONS
# from the thesis's group descriptions (see each registration table's header), not measured data.
# Thesis result for the metric: normal mean 1.35 BW (min 1.00, max 1.70, sd 0.236), TKA mean 2.99 BW
# (min 2.09, max 4.56, sd 0.889).
name: outten2005
description: "Outten 2005 normal vs TKA cohort (reconstructed kinematics): max axial tibiofemoral force, 0-90 deg"
metric: tf_axial_bw
flexion_range_deg: [0, 90]
groups:
  normal:
    - ../subjects/cohort_normal_01.yaml
    - ../subjects/cohort_normal_02.yaml
    - ../subjects/cohort_normal_03.yaml
    - ../subjects/cohort_normal_04.yaml
    - ../subjects/cohort_normal_05.yaml
    - ../subjects/cohort_normal_06.yaml
    - ../subjects/cohort_normal_07.yaml
  tka:
    - ../subjects/cohort_tka_01.yaml
    - ../subjects/cohort_tka_02.yaml
    - ../subjects/cohort_tka_03.yaml
    - ../subjects/cohort_tka_04.yaml
    - ../subjects/cohort_tka_05.yaml
    - ../subjects/cohort_tka_06.yaml
    - ../subjects/cohort_tka_07.yaml
