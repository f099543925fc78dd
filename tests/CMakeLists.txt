# GoogleTest suites, one executable per area, registered with CTest.
include(GoogleTest)

# foresight_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
function(foresight_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  foresight_target_defaults(${name})
  # Runtime environment (OMP_WAIT_POLICY, LP_NUM_THREADS) comes from scripts/env.sh.
  if(ARG_LABELS)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${FORESIGHT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${FORESIGHT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foresight_add_subdirs()
