# ravon-record and ravon-replay: the recorder's queues, a full disk, the throughput check, and the fake
# bench's record-and-replay loop (fake GigE cameras on loopback as child processes; skips without root).
ravon_add_test(record_tests SOURCES recorder_test.cpp
  LINKS ravon_record_core ravon::mocks_can ravon::mocks_recording LABELS threaded SERIAL)

ravon_add_test(record_replay_tests SOURCES fake_bench_record_replay_test.cpp ../aravis/child_process.cpp
  ../aravis/tsan_options.cpp
  LINKS ravon_record_core ravon_replay_core ravon::aravis ravon_fake_stereo_core ravon::mocks_can ravon::mocks_sim
  LABELS threaded slow)
target_compile_definitions(record_replay_tests PRIVATE RAVON_FAKE_STEREO="$<TARGET_FILE:ravon-fake-stereo>")
add_dependencies(record_replay_tests ravon-fake-stereo)

ravon_add_test(record_cli_tests SOURCES record_replay_cli_test.cpp ../aravis/child_process.cpp
  LINKS ravon::can ravon::mocks_can ravon::mocks_recording ravon_fake_stereo_core opencv_imgcodecs
  LABELS threaded)
target_compile_definitions(record_cli_tests PRIVATE RAVON_RECORD="$<TARGET_FILE:ravon-record>"
  RAVON_REPLAY="$<TARGET_FILE:ravon-replay>" RAVON_FAKE_STEREO="$<TARGET_FILE:ravon-fake-stereo>")
add_dependencies(record_cli_tests ravon-record ravon-replay ravon-fake-stereo)
