# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:ff8683678fe55af6 correction.safetensors:1a569f627cde001a norm_stats.json:4067106070e06682"
policy: "model.safetensors:9553f6fc4a76aaf8 norm_stats.json:4067106070e06682"
