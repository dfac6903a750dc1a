ravon_add_test(local_map_tests
  SOURCES
    dense_stereo_test.cpp
    grid_projection_test.cpp
    params_test.cpp
  LINKS ravon::vo_local_map)

