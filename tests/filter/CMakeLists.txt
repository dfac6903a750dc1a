ravon_add_test(filter_tests
  SOURCES
    flow_prediction_test.cpp
    odometry_gate_test.cpp
    flow_overlay_test.cpp
  LINKS ravon::vo)

# The sweep on a short run (track20 at 0 and 25 % coverage, and slip, at 320x240; 40 and 60 % at 640x480):
# ~70 s, so it carries the `slow` label.
ravon_add_test(filter_sweep_tests SOURCES sweep_regression_test.cpp LINKS ravon_sweep_core LABELS slow CORES 1)

# The sweep with the cameras on the simulated pan/tilt unit (issue 23): ~40 s, so `slow`.
ravon_add_test(filter_head_sweep_tests SOURCES head_sweep_test.cpp LINKS ravon_sweep_core LABELS slow CORES 1)
