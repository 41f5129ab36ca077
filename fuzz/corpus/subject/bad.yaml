name: x
side: up
body_weight_N: -1
