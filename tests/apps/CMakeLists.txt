ravon_add_test(apps_tests SOURCES ravon_sim_test.cpp LINKS ravon::mocks)
add_dependencies(apps_tests ravon-sim)
target_compile_definitions(apps_tests PRIVATE RAVON_SIM_BINARY="$<TARGET_FILE:ravon-sim>")
