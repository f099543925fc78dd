if(NOT FORESIGHT_WITH_TORCH)
  return()
endif()
foresight_add_test(policy_model_test
  SOURCES config_test.cc model_test.cc flow_matching_test.cc correction_test.cc policy_test.cc
  LIBS foresight_pi05)
