format: jointload-fitted-kinematics-1
channels: {}
