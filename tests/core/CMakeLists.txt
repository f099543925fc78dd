foresight_add_test(core_test
  SOURCES rng_test.cc yaml_fields_test.cc image_io_test.cc crash_report_test.cc paths_test.cc
    interrupt_test.cc
  LIBS foresight_core)
