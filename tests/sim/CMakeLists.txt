ravon_add_test(sim_tests
  SOURCES
    sim_test_config.cpp
    renderer_test.cpp
    world_images_test.cpp
    disturber_test.cpp
    clock_test.cpp
    wheels_test.cpp
    head_test.cpp
    obstacle_truth_test.cpp
  LINKS ravon::mocks_sim ravon::timesync opencv_imgproc opencv_calib3d CORES 1)
# The renderer tests use the library's private headers.
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/mocks/sim)

ravon_add_test(sim_camera_tests SOURCES sim_test_config.cpp stereo_camera_test.cpp LINKS ravon::mocks_sim
               LABELS threaded)
