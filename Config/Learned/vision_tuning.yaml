# Written by `cuefusion learn vision`; validation = 50 + 50 images.
seed: 1
color_map:
  labelled_cells: 19902
  validation_pixel_accuracy: 0.84759739583333338
mser_sift:
  sigma_option: max_axis
  threshold: 2
  validation_tp_rate: 0.90000000000000002
  validation_tn_rate: 0.62
  database_size: 2608
mser_sift_candidates:
  - sigma_option: k_sqrt
    k: 1
    threshold: 2
    validation_tp_rate: 0.90000000000000002
    validation_tn_rate: 0.57999999999999996
    database_size: 2627
  - sigma_option: k_sqrt
    k: 1.1499999999999999
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.54000000000000004
    database_size: 2621
  - sigma_option: k_sqrt
    k: 1.3
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.52000000000000002
    database_size: 2562
  - sigma_option: k_sqrt
    k: 1.45
    threshold: 2
    validation_tp_rate: 0.80000000000000004
    validation_tn_rate: 0.52000000000000002
    database_size: 2489
  - sigma_option: k_sqrt
    k: 1.6000000000000001
    threshold: 2
    validation_tp_rate: 0.81999999999999995
    validation_tn_rate: 0.59999999999999998
    database_size: 2399
  - sigma_option: max_axis
    threshold: 2
    validation_tp_rate: 0.90000000000000002
    validation_tn_rate: 0.62
    database_size: 2608
sift:
  threshold: 14
  validation_tp_rate: 0.83999999999999997
  validation_tn_rate: 0.90000000000000002
  database_size: 9929
fern:
  threshold: 10
  validation_tp_rate: 0.97999999999999998
  validation_tn_rate: 0.56000000000000005
