# foresight_predicates: LIBERO goal predicates bound to a compiled MuJoCo model.
add_library(foresight_predicates
  articulation.cc
  geometry.cc
  registry.cc
  scene_index.cc
)
target_link_libraries(foresight_predicates PUBLIC foresight_core mujoco::mujoco)
foresight_target_defaults(foresight_predicates)
