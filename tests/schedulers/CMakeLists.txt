foresight_add_test(schedulers_test
  SOURCES conformance_test.cc latency_test.cc rtc_test.cc vlash_test.cc foresight_test.cc
  LIBS foresight_schedulers foresight_fake_policy)
