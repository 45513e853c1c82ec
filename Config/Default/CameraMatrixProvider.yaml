# NAO top camera on the head (metres, radians); the same model Sim2D renders with.
neck_height_m: 0.4265
camera_forward_m: 0.0539
camera_up_m: 0.0679
camera_tilt_rad: 0.0209
max_abs_head_yaw_rad: 2.09
min_head_pitch_rad: -0.7
max_head_pitch_rad: 0.55
