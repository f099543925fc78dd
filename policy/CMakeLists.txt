# foresight_policy_api: the torch-free Policy interface that schedulers talk to.
add_library(foresight_policy_api INTERFACE)
target_link_libraries(foresight_policy_api INTERFACE foresight_core)

# Sub-folders (schedulers/, pi05/, weights/, ...) each define their own target.
foresight_add_subdirs()
