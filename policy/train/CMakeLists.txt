# foresight_train_data: demonstrations, samplers, augmentation, batches (torch-free).
# foresight_train: the libtorch training loop, checkpoints and the correction evaluation.
add_library(foresight_train_data
  augment.cc
  batch_maker.cc
  batch_queue.cc
  demo_source.cc
  hdf5_demos.cc
  model_config_yaml.cc
  samplers.cc
  train_config.cc
  trained_processing.cc
)
target_include_directories(foresight_train_data PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(foresight_train_data PUBLIC foresight_core foresight_preprocess foresight_text
                      yaml-cpp PRIVATE ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
# pi05/config.h is torch-free; its reader lives in foresight_pi05 (torch builds only), so the
# data library only uses the struct.
target_include_directories(foresight_train_data PUBLIC ${CMAKE_SOURCE_DIR})
foresight_target_defaults(foresight_train_data)
foresight_app_library(foresight_train_data)

if(NOT FORESIGHT_WITH_TORCH)
  return()
endif()

add_library(foresight_train
  checkpoint.cc
  eval_correction.cc
  optimizer.cc
  prefix_cache.cc
  torch_helpers.cc
  trainer.cc
)
target_link_libraries(foresight_train PUBLIC foresight_train_data foresight_pi05 foresight_weights
                      ${TORCH_LIBRARIES})
foresight_target_defaults(foresight_train)
foresight_app_library(foresight_train)
target_compile_definitions(foresight_train PUBLIC FORESIGHT_WITH_TRAIN=1)
