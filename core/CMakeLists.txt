# foresight_core: shared types, errors, RNG, config reading, image IO. No MuJoCo, no torch.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${FORESIGHT_SOURCE_DIR}
                OUTPUT_VARIABLE FORESIGHT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT FORESIGHT_GIT_REVISION)
  set(FORESIGHT_GIT_REVISION unknown)
endif()

add_library(foresight_core
  image_io.cc
  paths.cc
  progress.cc
  yaml_fields.cc
)
target_include_directories(foresight_core PUBLIC ${FORESIGHT_SOURCE_DIR})
target_link_libraries(foresight_core PUBLIC yaml-cpp PkgConfig::STB Threads::Threads)
target_compile_definitions(foresight_core PRIVATE
  FORESIGHT_GIT_REVISION="${FORESIGHT_GIT_REVISION}")
foresight_target_defaults(foresight_core)
