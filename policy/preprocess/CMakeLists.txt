# foresight_preprocess: camera images and state/action normalisation for π0.5 (torch-free).
add_library(foresight_preprocess
  camera_input.cc
  image_resize.cc
  norm_stats.cc
)
target_link_libraries(foresight_preprocess PUBLIC foresight_core PRIVATE nlohmann_json::nlohmann_json)
foresight_target_defaults(foresight_preprocess)
foresight_app_library(foresight_preprocess)
