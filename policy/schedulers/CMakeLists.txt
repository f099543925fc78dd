# foresight_schedulers: the asynchronous-inference schedulers and the latency model.
# Depends only on foresight_core and foresight_policy_api: never torch, never MuJoCo.
file(GLOB FORESIGHT_SCHEDULER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
add_library(foresight_schedulers ${FORESIGHT_SCHEDULER_SOURCES})
target_link_libraries(foresight_schedulers PUBLIC foresight_core foresight_policy_api)
foresight_target_defaults(foresight_schedulers)
foresight_app_library(foresight_schedulers)
