# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
policy: "model.safetensors:1a7abf196cc08148 norm_stats.json:4067106070e06682"
