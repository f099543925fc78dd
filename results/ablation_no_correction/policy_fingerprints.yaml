# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:d3e125aebf322fd8 correction.safetensors:35aafa803e806260 norm_stats.json:4067106070e06682"
policy: "model.safetensors:9553f6fc4a76aaf8 norm_stats.json:4067106070e06682"
