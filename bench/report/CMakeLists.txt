# foresight_report: Table 1 / per-task reports and gnuplot PNGs of a run directory; the main job.
add_library(foresight_report report.cc plots.cc default_job.cc goal_progress.cc)
target_link_libraries(foresight_report PUBLIC foresight_sweep foresight_records)
foresight_target_defaults(foresight_report)
foresight_app_library(foresight_report)
