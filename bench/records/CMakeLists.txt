# foresight_records: per-episode records (JSON Lines), Wilson intervals and Table-1 rendering.
add_library(foresight_records episode_record.cc jsonl.cc wilson.cc table.cc compare.cc gaps.cc)
target_link_libraries(foresight_records PUBLIC foresight_core foresight_schedulers
                      nlohmann_json::nlohmann_json)
if(ZLIB_FOUND)
  target_link_libraries(foresight_records PRIVATE ZLIB::ZLIB)
  target_compile_definitions(foresight_records PRIVATE FORESIGHT_HAVE_ZLIB=1)
endif()
foresight_target_defaults(foresight_records)
foresight_app_library(foresight_records)
