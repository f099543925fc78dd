# foresight_runner: closed-loop episodes (virtual clock and real time), the policy factory and
# device profiles. Torch-free: torch policies register through RegisterPolicy.
add_library(foresight_runner
  delayed_policy.cc
  device_profile.cc
  episode_runner.cc
  init_store.cc
  policy_batcher.cc
  policy_factory.cc
  policy_pool.cc
  realtime_executor.cc
)
target_link_libraries(foresight_runner PUBLIC foresight_records foresight_schedulers
                      foresight_fake_policy foresight_tasks Threads::Threads)
foresight_target_defaults(foresight_runner)
foresight_app_library(foresight_runner)
