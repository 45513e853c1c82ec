# Written by `cuefusion learn vision`; validation = 50 + 50 images.
seed: 1
color_map:
  labelled_cells: 19850
  validation_pixel_accuracy: 0.84706562500000004
mser_sift:
  sigma_option: max_axis
  threshold: 2
  validation_tp_rate: 0.88
  validation_tn_rate: 0.57999999999999996
  database_size: 2486
mser_sift_candidates:
  - sigma_option: k_sqrt
    k: 1
    threshold: 2
    validation_tp_rate: 0.88
    validation_tn_rate: 0.52000000000000002
    database_size: 2509
  - sigma_option: k_sqrt
    k: 1.1499999999999999
    threshold: 2
    validation_tp_rate: 0.85999999999999999
    validation_tn_rate: 0.5
    database_size: 2503
  - sigma_option: k_sqrt
    k: 1.3
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.52000000000000002
    database_size: 2434
  - sigma_option: k_sqrt
    k: 1.45
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.5
    database_size: 2365
  - sigma_option: k_sqrt
    k: 1.6000000000000001
    threshold: 2
    validation_tp_rate: 0.83999999999999997
    validation_tn_rate: 0.54000000000000004
    database_size: 2282
  - sigma_option: max_axis
    threshold: 2
    validation_tp_rate: 0.88
    validation_tn_rate: 0.57999999999999996
    database_size: 2486
sift:
  threshold: 14
  validation_tp_rate: 0.83999999999999997
  validation_tn_rate: 0.88
  database_size: 9312
fern:
  threshold: 10
  validation_tp_rate: 1
  validation_tn_rate: 0.56000000000000005
