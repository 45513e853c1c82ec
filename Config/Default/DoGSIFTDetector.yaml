# SIFT baseline: OpenCV's full DoG + SIFT with the same database format and classifier.
database: dog_sift_database.bin
match_threshold: 0          # 0: the threshold learned with the database
obstacle_height_m: 0.58
grouping:
  link_px: 16.0
  link_factor: 1.5
  extent_factor: 1.0
