ravon_add_test(aravis_pairing_tests SOURCES frame_pairer_test.cpp LINKS ravon::aravis)
# What ravon-fake-stereo serves when: the frame picked for each frame boundary, and its stamp.
ravon_add_test(fake_stereo_library_tests SOURCES frame_library_test.cpp LINKS ravon_fake_stereo_core)
# The simulated encoder DSP it serves with --dsp-pty, in step with the frames.
ravon_add_test(fake_stereo_dsp_tests SOURCES dsp_pty_server_test.cpp
  LINKS ravon_fake_stereo_core ravon::can ravon::mocks_sim LABELS threaded CORES 1)
# The pan/tilt unit it serves beside the DSP on the same pty, and the host's commands to it.
ravon_add_test(fake_stereo_head_tests SOURCES served_head_test.cpp LINKS ravon_fake_stereo_core ravon::can
  LABELS threaded)

# Over the real GigE Vision protocol on loopback, against ravon-fake-stereo started as a child process.
# Each test case uses addresses of its own (127.0.x.1 and 127.0.x.2, added to lo when run as root) so
# that ctest may run them in parallel; without root and without those addresses they skip.
ravon_add_test(aravis_loopback_tests SOURCES loopback_test.cpp child_process.cpp tsan_options.cpp
  LINKS ravon::aravis ravon_fake_stereo_core ravon::test_support LABELS threaded)
target_compile_definitions(aravis_loopback_tests PRIVATE RAVON_FAKE_STEREO="$<TARGET_FILE:ravon-fake-stereo>")
add_dependencies(aravis_loopback_tests ravon-fake-stereo)
