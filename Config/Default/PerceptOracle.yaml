# PerceptOracle: the navigation trials' stand-in for the rendered camera schemes. Detection
# rates by distance and the rate of robots hidden behind a nearer one, as the rendered ColorMap
# (color) and MSERSIFTDetector (feature) showed them over whole runs of crossing-dense-rendered:
#   cuefusion experiment camera-rates --runs 20 --seed 101 --jobs 2
# (docs/results-navigation.md, "Session 20"). Knots: [distance_m, rate], held beyond the ends.
# Noise and false_positive_rate stay the code's defaults: the rendered percepts that match no
# robot (VC 0.09, VM 0.13 per cycle) are mostly robots at a wrong distance, not phantoms.
color:
  detection_rate_by_distance: [[0.35, 0.595], [0.45, 0.493], [0.55, 0.346], [0.65, 0.546],
                               [0.75, 0.683], [0.85, 0.978], [0.95, 0.941], [1.125, 0.949],
                               [1.375, 0.909], [1.625, 0.809], [1.875, 0.593], [2.125, 0.359],
                               [2.375, 0.033]]
  hidden_rate_factor: 0.531
  min_range_m: 0.0  # the knots carry the near fall-off
  max_range_m: 2.5  # beyond it the rendered VC finds under 1 %
feature:
  detection_rate_by_distance: [[0.35, 0.056], [0.45, 0.309], [0.55, 0.552], [0.65, 0.756],
                               [0.75, 0.79], [0.85, 0.822], [0.95, 0.828], [1.125, 0.872],
                               [1.375, 0.878], [1.625, 0.845], [1.875, 0.831], [2.125, 0.797],
                               [2.375, 0.789], [2.75, 0.825], [3.25, 0.656], [3.75, 0.565]]
  hidden_rate_factor: 0.338
  min_range_m: 0.0
  max_range_m: 4.0
