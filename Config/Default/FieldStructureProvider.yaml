# The field's fixed structure as the robot knows it (field frame, origin at the centre; 0
# switches a part off). SonarModel recognises its echoes, PotentialFieldWalker keeps clear of
# it; `check-config` holds it against each scenario's Sim2D field.
barrier_half_x_m: 5.2  # inner faces of the barrier: the SPL carpet, 10.4 x 7.4 m
barrier_half_y_m: 3.7
goal_line_half_x_m: 4.5  # the goal lines; 0: no goals
goal_half_width_m: 0.75  # post centres (SPL goal 1.5 m wide)
goal_depth_m: 0.5  # the net's back behind the goal line
goal_post_radius_m: 0.05
