# Learned by `cuefusion learn error-models`: expected absolute error of each scheme's
# distance (m) and bearing (rad) as a polynomial in the measured (d, bearing).
provenance:
  command: cuefusion learn error-models
  config_scenario: fusion-oracle
  percepts: "ORACLE FALLBACK: scenario 'fusion-oracle' takes VC and VM from PerceptOracle"
  poses: 400
  seed: 1
schemes:
  us:
    distance:
      degree: 0
      coefficients: [0.01705692726]
      offset: -0.1897915621
      distance_range_m: [0.2, 1.483268512]
      bearing_range_rad: [-0.4363, 0.4363]
      min_error: 0.001
      fit:
        train_rmse: 0.01235352969
        validation_rmse: 0.01242158321
        mean_abs_error: 0.01705692726
        samples: 259
        outliers: 4
  vc:
    distance:
      degree: 3
      coefficients: [0.1547097829, 0.06770132201, -0.1304719113, 0.120215793, -0.003754912787, -0.02379894354, 0.2249422072, 0.177273271, -0.1042043953, 0.1490112725]
      offset: 0.01463466922
      distance_range_m: [0.4348565825, 2.599370698]
      bearing_range_rad: [-0.4935113855, 0.4568060905]
      min_error: 0.001
      fit:
        train_rmse: 0.1150256813
        validation_rmse: 0.1213877858
        mean_abs_error: 0.156874221
        samples: 189
        outliers: 24
    bearing:
      degree: 0
      coefficients: [0.03696781205]
      offset: -0.002107705231
      distance_range_m: [0.3660221733, 2.599370698]
      bearing_range_rad: [-0.4935113855, 0.4568060905]
      min_error: 0.001
      fit:
        train_rmse: 0.02986138857
        validation_rmse: 0.03031843157
        mean_abs_error: 0.03696781205
        samples: 211
        outliers: 2
  vm:
    distance:
      degree: 3
      coefficients: [0.1972735004, -0.008212324748, -0.08997103225, 0.08625738141, 0.01576089247, -0.07414016257, 0.3859440023, 0.2134381247, -0.01021413962, 0.07947092918]
      offset: 0.02218655229
      distance_range_m: [0.5228681929, 4.643129449]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.1366271893
        validation_rmse: 0.1413164827
        mean_abs_error: 0.1845412791
        samples: 354
        outliers: 41
    bearing:
      degree: 0
      coefficients: [0.02233486246]
      offset: 0.001131368112
      distance_range_m: [0.4564100442, 4.643129449]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.01586434302
        validation_rmse: 0.01596495293
        mean_abs_error: 0.02233486246
        samples: 393
        outliers: 2
