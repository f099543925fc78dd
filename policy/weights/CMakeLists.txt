# foresight_weights_core: safetensors reading/writing, checkpoint layouts (torch-free).
add_library(foresight_weights_core
  dtype.cc
  layout.cc
  load_options.cc
  safetensors_file.cc
  safetensors_writer.cc
  tensor_map.cc
)
target_link_libraries(foresight_weights_core PUBLIC foresight_core nlohmann_json::nlohmann_json)
foresight_target_defaults(foresight_weights_core)
foresight_app_library(foresight_weights_core)

# foresight_weights: safetensors <-> torch::Tensor and module state loading/saving.
if(FORESIGHT_WITH_TORCH)
  add_library(foresight_weights
    module_loader.cc
    torch_tensor.cc
  )
  target_link_libraries(foresight_weights PUBLIC foresight_weights_core ${TORCH_LIBRARIES})
  foresight_target_defaults(foresight_weights)
endif()
