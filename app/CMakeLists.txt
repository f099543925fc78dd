# The single `foresight` CLI binary. Subcommands: one self-registering cmd_<name>.cc each (see
# command.h). It links every module library this build defines.
# register_<what>.cc: plug-ins the binary adds to a module's registry (e.g. the torch policy
# into the torch-free policy factory).
file(GLOB FORESIGHT_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/register_*.cc)
add_executable(foresight main.cc command_registry.cc ${FORESIGHT_CMD_SOURCES})
foresight_protobuf_first(foresight)
target_link_libraries(foresight PRIVATE foresight_core CLI11::CLI11)
get_property(_modules GLOBAL PROPERTY FORESIGHT_APP_LIBS)
foreach(_lib ${_modules})
  target_link_libraries(foresight PRIVATE ${_lib})
endforeach()
foresight_target_defaults(foresight)
# Exported symbols let the crash report (core/crash_report.h) name our own frames.
set_target_properties(foresight PROPERTIES ENABLE_EXPORTS ON)
