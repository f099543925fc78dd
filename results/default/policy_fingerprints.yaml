# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:869b7a2a7321c22f correction.safetensors:12daf9ce66d82dcc norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:869b7a2a7321c22f correction.safetensors:12daf9ce66d82dcc norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:a7e8852e3da8352f norm_stats.json:4067106070e06682"
policy: "model.safetensors:2597eb3292167d61 norm_stats.json:4067106070e06682"
