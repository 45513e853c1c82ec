# The office's room: walls around a 6 x 5 m floor (the scenario's 5 x 4 m field inside a 0.5 m
# border), no goals.
barrier_half_x_m: 3.0
barrier_half_y_m: 2.5
goal_line_half_x_m: 0
