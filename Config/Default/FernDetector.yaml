# FERN baseline: the classifier's parameters are stored in the learned model.
model: fern_model.bin
match_threshold: 0          # 0: the threshold learned with the model
location:
  obstacle_height_m: 0.58            # NAO height
  max_distance_disagreement: 1.8     # voted box: ground vs height distance ratio (else rejected)
  max_distance_m: 8.0                # farther locations are rejected
  require_votes: false              # groups without votes are not located
