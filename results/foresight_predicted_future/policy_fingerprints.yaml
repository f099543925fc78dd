# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:5dd78f01f0644dc9 correction.safetensors:6011df23c6e5f378 norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:5dd78f01f0644dc9 correction.safetensors:6011df23c6e5f378 norm_stats.json:4067106070e06682"
policy: "model.safetensors:86489c2a0e0663de norm_stats.json:4067106070e06682"
