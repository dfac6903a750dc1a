ravon_add_test(apps_tests SOURCES ravon_sim_test.cpp LINKS ravon::mocks)
add_dependencies(apps_tests ravon-sim)
target_compile_definitions(apps_tests PRIVATE RAVON_SIM_BINARY="$<TARGET_FILE:ravon-sim>")

# ravon-vo: the pipeline in process (finite and scripted live sources, faults) and the program under SIGTERM.
if(TARGET ravon_vo_app)
  ravon_add_test(ravon_vo_pipeline_tests SOURCES ravon_vo_pipeline_test.cpp ravon_vo_faults_test.cpp
    LINKS ravon_vo_app LABELS threaded)
  ravon_add_test(ravon_vo_signal_tests SOURCES ravon_vo_signal_test.cpp LINKS ravon::hal LABELS threaded)
  add_dependencies(ravon_vo_signal_tests ravon-vo)
  target_compile_definitions(ravon_vo_signal_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>")
endif()
