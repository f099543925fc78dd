# FNV-1a 64 of the files each policy loads (checked when the run is resumed)
method_policies.foresight: "model.safetensors:bfcf84b076cc23a6 correction.safetensors:7c4d1b03bd5e306d norm_stats.json:4067106070e06682"
method_policies.foresight_sched: "model.safetensors:bfcf84b076cc23a6 correction.safetensors:7c4d1b03bd5e306d norm_stats.json:4067106070e06682"
method_policies.vlash: "model.safetensors:ab9907459f9db844 norm_stats.json:1a6ace05ae22b429"
policy: "model.safetensors:e93758625fb3c619 norm_stats.json:4067106070e06682"
