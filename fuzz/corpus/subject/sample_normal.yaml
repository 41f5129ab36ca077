# Bundled subject (RECONSTRUCTION, not measured data): see the header of sample_normal_registration.csv.
name: sample_normal
group: normal
side: right
facing: left
fluoroscope_rotation_deg: 0
body_weight_N: 757
max_flexion_deg: 120
cruciates: {acl: true, pcl: true}
registration: sample_normal_registration.csv
provenance: "reconstructed from Outten 2005 section 3.1 (rollback, femoral rotation, flexion range and increments); not measured"
