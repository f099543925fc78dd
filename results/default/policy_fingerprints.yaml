# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:a077863d6b889d67 correction.safetensors:40be8ab91a8f607a norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:a077863d6b889d67 correction.safetensors:40be8ab91a8f607a norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:a7e8852e3da8352f norm_stats.json:4067106070e06682"
policy: "model.safetensors:2597eb3292167d61 norm_stats.json:4067106070e06682"
