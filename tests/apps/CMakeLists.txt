ravon_add_test(apps_tests SOURCES ravon_sim_test.cpp LINKS ravon::mocks CORES 1)
add_dependencies(apps_tests ravon-sim)
target_compile_definitions(apps_tests PRIVATE RAVON_SIM_BINARY="$<TARGET_FILE:ravon-sim>")

# ravon-vo: the pipeline in process (finite and scripted live sources, faults, an unreadable dataset image)
# and the program under SIGTERM.
ravon_add_test(ravon_vo_pipeline_tests SOURCES ravon_vo_pipeline_test.cpp ravon_vo_faults_test.cpp
  ravon_vo_unreadable_image_test.cpp thinned_path_test.cpp LINKS ravon_vo_app LABELS threaded)
# Cameras on a moving pan/tilt head: the simulated unit on CAN into each frame's extrinsics, against the
# fixed head; frames.csv's head columns.
ravon_add_test(ravon_vo_head_tests SOURCES ravon_vo_head_test.cpp LINKS ravon_vo_app LABELS threaded CORES 1)
# What goes out on /vo/odom and /vo/status, from pose records (no DDS).
ravon_add_test(ravon_vo_publication_tests SOURCES vo_publication_test.cpp LINKS ravon_vo_app)
ravon_add_test(ravon_vo_signal_tests SOURCES ravon_vo_signal_test.cpp LINKS ravon::hal LABELS threaded CORES 1)
add_dependencies(ravon_vo_signal_tests ravon-vo)
target_compile_definitions(ravon_vo_signal_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>")

# The bench end to end: ravon-fake-stereo on loopback and ravon-vo --config, as two processes (root adds the
# loopback addresses; without them it skips).
ravon_add_test(ravon_vo_bench_tests SOURCES ravon_vo_bench_test.cpp ${PROJECT_SOURCE_DIR}/tests/aravis/child_process.cpp
  LINKS ravon_fake_stereo_core ravon::aravis ravon::mocks_sim ravon::test_support ravon_trajectory_tools
  LABELS threaded slow SERIAL)
target_include_directories(ravon_vo_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/aravis)
add_dependencies(ravon_vo_bench_tests ravon-vo ravon-fake-stereo ravon-record)
target_compile_definitions(ravon_vo_bench_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>"
  RAVON_FAKE_STEREO="$<TARGET_FILE:ravon-fake-stereo>" RAVON_RECORD_BINARY="$<TARGET_FILE:ravon-record>")

# A ravon-record recording replayed by ravon-vo --asl against the live run (issue 21, defect 4).
ravon_add_test(ravon_vo_recording_replay_tests SOURCES ravon_vo_recording_replay_test.cpp
  LINKS ravon::rig ravon::mocks_recording ravon::test_support LABELS slow CORES 1)
add_dependencies(ravon_vo_recording_replay_tests ravon-vo ravon-record)
target_compile_definitions(ravon_vo_recording_replay_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>"
  RAVON_RECORD_BINARY="$<TARGET_FILE:ravon-record>")

# ravon-vo with its odometry from ravon-odom-node over DDS on loopback, against the in-process run.
ravon_add_test(ravon_vo_dds_odometry_tests SOURCES ravon_vo_dds_odometry_test.cpp LINKS ravon::hal ravon::test_support
  LABELS threaded slow SERIAL)
add_dependencies(ravon_vo_dds_odometry_tests ravon-vo ravon-odom-node)
target_compile_definitions(ravon_vo_dds_odometry_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>"
  RAVON_ODOM_NODE_BINARY="$<TARGET_FILE:ravon-odom-node>")

# The trajectory metrics' per-motion error, shared by the sweeps' step logs.
ravon_add_test(trajectory_metrics_tests SOURCES trajectory_metrics_test.cpp LINKS ravon_trajectory_tools)
# The sweeps' oracle control.
ravon_add_test(mask_oracle_tests SOURCES mask_oracle_test.cpp LINKS ravon_trajectory_tools)

# The live view's parts (top view, status line, keys), and the window itself under Xvfb (skips without it).
ravon_add_test(live_view_parts_tests SOURCES live_view_parts_test.cpp LINKS ravon_vo_app)
ravon_add_test(map_mailbox_tests SOURCES map_mailbox_test.cpp LINKS ravon_vo_app LABELS threaded)
find_package(X11 REQUIRED)
ravon_add_test(ravon_vo_live_view_tests SOURCES ravon_vo_live_view_test.cpp
  LINKS ravon::test_support X11::X11 opencv_imgcodecs LABELS display CORES 1)
add_dependencies(ravon_vo_live_view_tests ravon-vo)
target_compile_definitions(ravon_vo_live_view_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>"
  RAVON_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")

# ravon-vo --map end to end: map.csv, the top view, and the grid on /local_map over DDS on loopback.
ravon_add_test(ravon_vo_map_tests SOURCES ravon_vo_map_test.cpp LINKS ravon::dds ravon::test_support opencv_imgcodecs
  LABELS threaded CORES 1)
add_dependencies(ravon_vo_map_tests ravon-vo)
target_compile_definitions(ravon_vo_map_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>")

# ravon-vo's device clocks on /time_health, read back by a DDS reader in this process.
ravon_add_test(ravon_vo_time_health_tests SOURCES ravon_vo_time_health_test.cpp LINKS ravon::dds ravon::timesync
  ravon::test_support LABELS threaded CORES 1)
add_dependencies(ravon_vo_time_health_tests ravon-vo)
target_compile_definitions(ravon_vo_time_health_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>")

# ravon-ptu against the emulated pan/tilt unit: its server in this process, and ravon-fake-stereo --dsp-pty
# serving it beside the DSP and the cameras (root adds the loopback addresses; without them that case skips).
ravon_add_test(ravon_ptu_tests SOURCES ravon_ptu_test.cpp ${PROJECT_SOURCE_DIR}/tests/aravis/child_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/aravis/tsan_options.cpp LINKS ravon_fake_stereo_core ravon::aravis
  LABELS threaded CORES 1)
target_include_directories(ravon_ptu_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/aravis)
add_dependencies(ravon_ptu_tests ravon-ptu ravon-fake-stereo)
target_compile_definitions(ravon_ptu_tests PRIVATE RAVON_PTU_BINARY="$<TARGET_FILE:ravon-ptu>"
  RAVON_FAKE_STEREO="$<TARGET_FILE:ravon-fake-stereo>")
