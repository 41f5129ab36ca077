# Test subject for kinematics_input tests (synthetic; not a measured subject).
name: synthetic_nine
group: normal
side: right
facing: left
fluoroscope_rotation_deg: 0
body_weight_N: 757
max_flexion_deg: 120
cruciates: {acl: true, pcl: false}
registration: registration_9.csv
provenance: "synthetic test fixture (not measured)"
