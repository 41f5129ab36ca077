name: small
description: "two groups of the harness's empty subject files s1..s4"
metric: tf_axial_bw
flexion_range_deg: [0, 90]
groups:
  normal: [s1.yaml, s2.yaml]
  tka: [s3.yaml, s4.yaml]
