foresight_add_test(predicates_test
  SOURCES predicates_test.cc
  LIBS foresight_predicates)
foresight_add_test(task_loader_test
  SOURCES task_loader_test.cc
  LIBS foresight_task_spec)
if(TARGET foresight_tasks)
  foresight_add_test(init_state_test
    SOURCES init_state_test.cc
    LIBS foresight_tasks)
  foresight_add_test(episode_test
    SOURCES episode_test.cc
    LIBS foresight_tasks)
  foresight_add_test(all_tasks_test
    SOURCES all_tasks_test.cc
    LIBS foresight_tasks
    LABELS slow)
endif()
