foresight_add_test(demo_file_test
  SOURCES demo_file_test.cc
  LIBS foresight_demos)
foresight_add_test(expert_determinism_test
  SOURCES expert_determinism_test.cc
  LIBS foresight_expert)
foresight_add_test(demo_resume_test
  SOURCES demo_resume_test.cc
  LIBS foresight_demos
  LABELS slow)
foresight_add_test(expert_solves_test
  SOURCES expert_solves_test.cc
  LIBS foresight_expert
  LABELS slow)
foresight_add_test(future_state_calibration_test
  SOURCES future_state_calibration_test.cc
  LIBS foresight_expert foresight_schedulers)
foresight_add_test(action_noise_test
  SOURCES action_noise_test.cc
  LIBS foresight_expert)
foresight_add_test(frame_sink_test
  SOURCES frame_sink_test.cc
  LIBS foresight_demos)
