dt_s: inf
