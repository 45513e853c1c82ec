min_range_m: 0.2
max_range_m: 1.5
left_axis_rad: 0.4363
right_axis_rad: -0.4363
both_tolerance_m: 0.15
blind_edge_tolerance_m: 0.005  # a reading this near min_range_m is the blind zone edge: only an upper bound (nearer echoes read as the minimum)
