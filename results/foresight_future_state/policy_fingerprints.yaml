# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:e3edb29cc8a36685 correction.safetensors:11430d2699c7f62f norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:e3edb29cc8a36685 correction.safetensors:11430d2699c7f62f norm_stats.json:4067106070e06682"
policy: "model.safetensors:86489c2a0e0663de norm_stats.json:4067106070e06682"
