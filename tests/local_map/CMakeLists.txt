ravon_add_test(local_map_tests
  SOURCES
    dense_stereo_test.cpp
    grid_projection_test.cpp
    params_test.cpp
  LINKS ravon::vo_local_map CORES 1)

# The map over a simulated drive, scored against the simulator's truth (~35 s): label slow.
ravon_add_test(local_map_sweep_tests SOURCES map_sweep_test.cpp LINKS ravon_sweep_core LABELS slow CORES 1)
