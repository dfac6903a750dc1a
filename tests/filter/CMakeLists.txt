ravon_add_test(filter_tests
  SOURCES
    flow_prediction_test.cpp
    odometry_gate_test.cpp
    flow_overlay_test.cpp
  LINKS ravon::vo)
