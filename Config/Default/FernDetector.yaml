# FERN baseline: the classifier's parameters are stored in the learned model.
model: fern_model.bin
match_threshold: 0          # 0: the threshold learned with the model
obstacle_height_m: 0.58
