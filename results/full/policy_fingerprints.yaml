# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:bcd8ccc3cd46ef7e correction.safetensors:8a9dbdf3f387ee83 norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:bcd8ccc3cd46ef7e correction.safetensors:8a9dbdf3f387ee83 norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:3bb46e509e38c632 norm_stats.json:1a6ace05ae22b429"
policy: "model.safetensors:86489c2a0e0663de norm_stats.json:4067106070e06682"
