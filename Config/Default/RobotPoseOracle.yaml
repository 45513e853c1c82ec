# RobotPoseOracle: the simulator's true pose plus Gaussian noise (an oracle, not a self-locator).
position_noise_m: 0.02
rotation_noise_rad: 0.01
seed: 1
