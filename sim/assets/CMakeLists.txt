# foresight_assets: MJCF generators for every LIBERO-like object and fixture category.
add_library(foresight_assets
  asset_library.cc
  cabinet.cc
  containers.cc
  groceries.cc
  lathe.cc
  microwave.cc
  mjcf_writer.cc
  racks.cc
  stove.cc
)
target_include_directories(foresight_assets PUBLIC ${FORESIGHT_SOURCE_DIR})
target_link_libraries(foresight_assets PUBLIC foresight_core)
foresight_target_defaults(foresight_assets)
foresight_app_library(foresight_assets)
