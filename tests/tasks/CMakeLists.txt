foresight_add_test(predicates_test
  SOURCES predicates_test.cc
  LIBS foresight_predicates)
