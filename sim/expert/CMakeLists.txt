# foresight_expert: the privileged scripted expert and its evaluation runner.
add_library(foresight_expert expert.cc grasps.cc primitives.cc skills.cc skill_pick_place.cc skill_push.cc
  skill_drawer.cc skill_knob_door.cc skill_microwave.cc expert_runner.cc)
target_link_libraries(foresight_expert PUBLIC foresight_tasks foresight_sim foresight_assets)
foresight_target_defaults(foresight_expert)
foresight_app_library(foresight_expert)
