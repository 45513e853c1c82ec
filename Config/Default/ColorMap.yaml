# Scheme VC: colour map learned by `cuefusion learn vision` (Config/Learned/color_map.bin).
table_file: color_map.bin
min_region_pixels: 8
# Lighting correction (docs/vision.md, "Lighting"): per-channel factors that bring the field's
# colour back to the colour it had under the light the table was learned for.
illumination:
  enabled: true
  reference_field_bgr: [49.3, 140.1, 59.4]  # Sim2D's carpet at gain 1 (IlluminationCorrectionTest)
  sample_step_px: 4
  min_field_fraction: 0.05  # of the sampled pixels; less field: the image is looked up as it is
  iterations: 3
  min_correction: 0.15  # factors within 15 % of 1 (the estimate varies up to 12 % with the view of the carpet) are not applied
  max_correction: 2.0
detector:
  min_part_pixels: 12
  group_gap_factor: 1.5
  min_group_gap_px: 4
  min_group_pixels: 30
  white_search_factor: 2.5
  min_white_ratio: 0.5
  robot_height_m: 0.58
  robot_width_m: 0.3
  robot_mean_width_m: 0.24  # centre of a robot cut off by the image's side: half this in from its visible edge (rendered truth boxes: 0.24 m, 10-90 % 0.20-0.27 m)
  border_margin_px: 1
  max_distance_disagreement: 2.0  # height vs feet distance, or visible part vs whole robot
  max_width_m: 1.0                # wider at its distance: not one robot
