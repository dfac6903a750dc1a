ravon_add_test(hal_tests SOURCES image_test.cpp result_test.cpp LINKS ravon::hal)
