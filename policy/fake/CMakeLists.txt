# foresight_fake_policy: scripted, torch-free policies for scheduler tests and smoke runs.
add_library(foresight_fake_policy scripted_policy.cc)
target_link_libraries(foresight_fake_policy PUBLIC foresight_policy_api)
foresight_target_defaults(foresight_fake_policy)
foresight_app_library(foresight_fake_policy)
