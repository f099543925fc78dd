# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:40e05ca9c78cbfff correction.safetensors:b4756bf6dcaeb2a5 norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:40e05ca9c78cbfff correction.safetensors:b4756bf6dcaeb2a5 norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:a760ee2b2fd2815f norm_stats.json:1a6ace05ae22b429"
policy: "model.safetensors:f713621c1470798b norm_stats.json:4067106070e06682"
