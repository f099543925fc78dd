# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
policy: "model.safetensors:cf17f5b32c86b9d9 norm_stats.json:4067106070e06682"
