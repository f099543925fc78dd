# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:0388d6d6dec7f615 correction.safetensors:40be8ab91a8f607a norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:0388d6d6dec7f615 correction.safetensors:40be8ab91a8f607a norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:bd01fd8ffe6287d2 norm_stats.json:4067106070e06682"
policy: "model.safetensors:e3276f083d819926 norm_stats.json:4067106070e06682"
