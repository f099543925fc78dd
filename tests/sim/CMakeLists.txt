foresight_add_test(sim_test
  SOURCES scene_test.cc model_test.cc controller_test.cc gripper_test.cc render_test.cc
          state_test.cc divergence_test.cc block_cache_test.cc render_backend_test.cc
  LIBS foresight_sim GTest::gmock)
