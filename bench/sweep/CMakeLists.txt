# foresight_sweep: sweep configs, parallel resumable sweeps, shards and merge.
add_library(foresight_sweep sweep_config.cc sweep_run.cc supersede.cc realtime_compare.cc)
target_link_libraries(foresight_sweep PUBLIC foresight_runner foresight_records)
foresight_target_defaults(foresight_sweep)
foresight_app_library(foresight_sweep)
