# foresight_core: shared types, errors, RNG, config reading, image IO. No MuJoCo, no torch.
# The revision header is regenerated at every build (core/git_revision.cmake).
set(FORESIGHT_GIT_REVISION_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.inc)
add_custom_target(foresight_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${FORESIGHT_SOURCE_DIR} -DOUT=${FORESIGHT_GIT_REVISION_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${FORESIGHT_GIT_REVISION_INC}
  COMMENT "git revision")

add_library(foresight_core
  crash_report.cc
  file_lock.cc
  hdf5_lock.cc
  image_io.cc
  interrupt.cc
  paths.cc
  progress.cc
  yaml_fields.cc
)
target_include_directories(foresight_core PUBLIC ${FORESIGHT_SOURCE_DIR})
target_link_libraries(foresight_core PUBLIC yaml-cpp PkgConfig::STB Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(foresight_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(foresight_core foresight_git_revision)
foresight_target_defaults(foresight_core)
