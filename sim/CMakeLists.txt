# foresight_sim: MuJoCo world, robot, OSC control, rendering, environment API.
# Neither OSMesa nor libEGL is linked: the render backend dlopens its GL library with
# RTLD_GLOBAL (sim/gl_library.h), so MuJoCo's GL loader finds exactly one provider. OSMesa's
# headers are still used for its types.
file(GLOB FORESIGHT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(foresight_sim ${FORESIGHT_SIM_SOURCES})
target_link_libraries(foresight_sim
  PUBLIC foresight_core mujoco::mujoco Eigen3::Eigen
  PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(foresight_sim PRIVATE ${OSMESA_INCLUDE_DIRS})
foresight_target_defaults(foresight_sim)
foresight_app_library(foresight_sim)

# Sub-folders (tasks/, predicates/, expert/, ...) each define their own target.
foresight_add_subdirs()
