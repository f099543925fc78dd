# foresight_task_spec: task files as data (loader, no MuJoCo model).
add_library(foresight_task_spec task_spec.cc)
target_link_libraries(foresight_task_spec PUBLIC foresight_core foresight_predicates)
foresight_target_defaults(foresight_task_spec)

if(NOT TARGET foresight_assets)
  message(STATUS "foresight_tasks: sim/assets not present yet; building the task loader only")
  return()
endif()

# foresight_tasks: the task registry, scenes, initial states and the episode protocol.
add_library(foresight_tasks
  episode.cc
  init_generation.cc
  init_sampler.cc
  init_state.cc
  task_check.cc
  task_registry.cc
  task_scene.cc
)
target_link_libraries(foresight_tasks
  PUBLIC foresight_task_spec foresight_predicates foresight_sim foresight_assets
  PRIVATE nlohmann_json::nlohmann_json)
foresight_target_defaults(foresight_tasks)
foresight_app_library(foresight_tasks)
