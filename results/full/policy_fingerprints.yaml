# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:f1ca3e7fce2db07a correction.safetensors:1eed44764ad99791 norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:f1ca3e7fce2db07a correction.safetensors:1eed44764ad99791 norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:d7974662c6a82f43 norm_stats.json:1a6ace05ae22b429"
policy: "model.safetensors:8e87d2bcb8de4c00 norm_stats.json:4067106070e06682"
