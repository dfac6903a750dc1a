ravon_add_test(timesync_tests
  SOURCES counter_unwrapper_test.cpp clock_mapper_test.cpp se2_test.cpp odometry_history_test.cpp
          head_kinematics_test.cpp head_pose_history_test.cpp frame_pairer_test.cpp chrony_tracking_test.cpp
          system_clock_step_detector_test.cpp
  LINKS ravon::timesync)

ravon_add_test(timesync_threaded_tests SOURCES concurrency_test.cpp LINKS ravon::timesync LABELS threaded)

ravon_add_test(timesync_chrony_tests SOURCES chrony_daemon_test.cpp LINKS ravon::timesync LABELS chrony)

# Aravis's fake GigE camera binds GVCP on 127.0.0.1: tests that do so must not run at the same time, hence
# a plain add_test with a resource lock (ravon_add_test's discovery sets labels and environment only).
pkg_check_modules(ARAVIS IMPORTED_TARGET aravis-0.8)
if(ARAVIS_FOUND)
  add_executable(timesync_aravis_tests aravis_fake_camera_test.cpp)
  ravon_target_defaults(timesync_aravis_tests)
  target_link_libraries(timesync_aravis_tests PRIVATE ravon::timesync PkgConfig::ARAVIS GTest::gtest_main)
  add_test(NAME timesync_aravis_fake_camera_stamps COMMAND timesync_aravis_tests)
  # Label timing: it judges scatter in microseconds, which a sanitizer's slowdown swamps (the asan preset
  # leaves it out; the mapper's logic runs under ASan in timesync_tests).
  set_tests_properties(timesync_aravis_fake_camera_stamps PROPERTIES LABELS "aravis;timing"
                       RESOURCE_LOCK aravis_gv_loopback RUN_SERIAL TRUE TIMEOUT 60)
endif()

if(TARGET ravon-clock-eval)
  foreach(check csv csv_header csv_counts counter_width slope_limit pan_tilt)
    add_test(NAME timesync_clock_eval_${check}
             COMMAND ${CMAKE_COMMAND} -DEVAL=$<TARGET_FILE:ravon-clock-eval>
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/clock_eval_${check}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/clock_eval/${check}.cmake)
  endforeach()
endif()
