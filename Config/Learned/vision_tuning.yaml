# Written by `cuefusion learn vision`; validation = 50 + 50 images.
seed: 1
color_map:
  labelled_cells: 19850
  validation_pixel_accuracy: 0.84706562500000004
mser_sift:
  sigma_option: max_axis
  match_ratio: 0.94999999999999996
  max_match_distance: 326
  vote_tolerance: 0.25
  threshold: 1
  validation_tp_rate: 0.81999999999999995
  validation_tn_rate: 0.93999999999999995
  database_size: 2486
mser_sift_candidates:
  - sigma_option: k_sqrt
    k: 1
    match_ratio: 0.80000000000000004
    max_match_distance: 0
    vote_tolerance: 0
    threshold: 1
    validation_tp_rate: 0.68000000000000005
    validation_tn_rate: 0.92000000000000004
    database_size: 2509
  - sigma_option: k_sqrt
    k: 1.1499999999999999
    match_ratio: 0.84999999999999998
    max_match_distance: 0
    vote_tolerance: 0
    threshold: 1
    validation_tp_rate: 0.71999999999999997
    validation_tn_rate: 0.80000000000000004
    database_size: 2503
  - sigma_option: k_sqrt
    k: 1.3
    match_ratio: 0.80000000000000004
    max_match_distance: 0
    vote_tolerance: 0
    threshold: 1
    validation_tp_rate: 0.66000000000000003
    validation_tn_rate: 0.92000000000000004
    database_size: 2434
  - sigma_option: k_sqrt
    k: 1.45
    match_ratio: 0.90000000000000002
    max_match_distance: 0
    vote_tolerance: 0
    threshold: 1
    validation_tp_rate: 0.80000000000000004
    validation_tn_rate: 0.68000000000000005
    database_size: 2365
  - sigma_option: k_sqrt
    k: 1.6000000000000001
    match_ratio: 1
    max_match_distance: 347
    vote_tolerance: 0
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.57999999999999996
    database_size: 2282
  - sigma_option: max_axis
    match_ratio: 0.94999999999999996
    max_match_distance: 326
    vote_tolerance: 0.25
    threshold: 1
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.93999999999999995
    database_size: 2486
sift:
  match_ratio: 0.90000000000000002
  max_match_distance: 0
  vote_tolerance: 0
  threshold: 7
  validation_tp_rate: 0.92000000000000004
  validation_tn_rate: 0.85999999999999999
  database_size: 9312
fern:
  decision_log_odds: 22.100000000000001
  threshold: 2
  validation_tp_rate: 0.85999999999999999
  validation_tn_rate: 0.80000000000000004
