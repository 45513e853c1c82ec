# Scheme VM. The extractor's parameters (sigma option, K, MSER delta, ...) and the learned
# match threshold come from the database, so a database always runs as it was built.
database: mser_sift_database.bin
match_threshold: 0          # 0: the threshold learned with the database (paper: 5)
location:
  obstacle_height_m: 0.58            # NAO height
  max_distance_disagreement: 1.8     # voted box: ground vs height distance ratio (else rejected)
  max_distance_m: 8.0                # farther locations are rejected
  require_votes: true               # groups without votes are not located
grouping:
  link_px: 16.0
  link_factor: 1.5
  extent_factor: 1.0
