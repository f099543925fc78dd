foresight_add_test(records_test SOURCES records_test.cc compare_test.cc gaps_test.cc LIBS foresight_records)
