foresight_add_test(predicates_test
  SOURCES predicates_test.cc
  LIBS foresight_predicates)
foresight_add_test(task_loader_test
  SOURCES task_loader_test.cc
  LIBS foresight_task_spec)
