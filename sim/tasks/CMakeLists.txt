# foresight_task_spec: task files as data (loader, no MuJoCo model).
add_library(foresight_task_spec task_spec.cc)
target_link_libraries(foresight_task_spec PUBLIC foresight_core foresight_predicates)
foresight_target_defaults(foresight_task_spec)
