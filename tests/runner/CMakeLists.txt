if(NOT TARGET foresight_runner)
  return()
endif()
foresight_add_test(runner_test
  SOURCES runner_test.cc sweep_config_test.cc policy_batcher_test.cc
  LIBS foresight_runner foresight_sweep)
foresight_add_test(goal_progress_test SOURCES goal_progress_test.cc LIBS foresight_report)
foresight_add_test(sweep_resume_test
  SOURCES sweep_resume_test.cc
  LIBS foresight_sweep foresight_report
  LABELS slow)
foresight_add_test(realtime_test
  SOURCES realtime_test.cc
  LIBS foresight_runner
  LABELS slow)
