# foresight_sim: MuJoCo world, robot, OSC control, rendering, environment API.
# OSMesa is linked directly (never libEGL: build-notes.md section 3) so MuJoCo's GL loader finds
# OSMesaGetProcAddress.
file(GLOB FORESIGHT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(foresight_sim ${FORESIGHT_SIM_SOURCES})
target_link_libraries(foresight_sim
  PUBLIC foresight_core mujoco::mujoco Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA)
foresight_target_defaults(foresight_sim)
foresight_app_library(foresight_sim)

# Sub-folders (tasks/, predicates/, expert/, ...) each define their own target.
foresight_add_subdirs()
