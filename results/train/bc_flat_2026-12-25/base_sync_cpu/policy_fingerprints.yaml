# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
policy: "model.safetensors:f713621c1470798b norm_stats.json:4067106070e06682"
