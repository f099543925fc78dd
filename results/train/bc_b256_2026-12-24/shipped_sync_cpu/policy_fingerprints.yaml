# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
policy: "model.safetensors:86489c2a0e0663de norm_stats.json:4067106070e06682"
