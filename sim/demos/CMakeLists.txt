# foresight_demos: LIBERO-layout HDF5 demonstration files (writer, reader, resumable generator).
add_library(foresight_demos bitmap_font.cc demo_file.cc demo_generator.cc frame_sink.cc)
target_include_directories(foresight_demos PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(foresight_demos
  PUBLIC foresight_expert foresight_tasks foresight_sim
  PRIVATE ${HDF5_C_LIBRARIES})
foresight_target_defaults(foresight_demos)
foresight_app_library(foresight_demos)
