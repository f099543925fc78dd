# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:21ba2c751a9159a8 correction.safetensors:2136b408b20c3dd9 norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:21ba2c751a9159a8 correction.safetensors:2136b408b20c3dd9 norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:4408fc16111c3f3a norm_stats.json:1a6ace05ae22b429"
policy: "model.safetensors:9553f6fc4a76aaf8 norm_stats.json:4067106070e06682"
