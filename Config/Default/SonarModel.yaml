min_range_m: 0.2
max_range_m: 1.5
left_axis_rad: 0.4363
right_axis_rad: -0.4363
both_tolerance_m: 0.15
