add_library(vo_test_synthetic STATIC synthetic.cpp)
ravon_target_defaults(vo_test_synthetic)
target_link_libraries(vo_test_synthetic PUBLIC ravon::vo opencv_imgproc)

ravon_add_test(vo_tests
  SOURCES
    feature_detector_test.cpp
    frame_loss_test.cpp
    lucas_kanade_test.cpp
    moving_head_test.cpp
    pose_refiner_test.cpp
    preemptive_ransac_test.cpp
    rectifier_test.cpp
    rigid_solver_test.cpp
    sliding_window_test.cpp
    stereo_matcher_test.cpp
    stereo_odometry_test.cpp
    temporal_tracker_test.cpp
    window_estimator_test.cpp
    window_factors_test.cpp
  LINKS vo_test_synthetic ravon::vo CORES 1)

# Runs the real data in ../shared/data (skipped without it); ~2 s in a normal build.
ravon_add_test(vo_data_tests SOURCES data_regression_test.cpp
  LINKS ravon::vo ravon::mocks_dataset ravon_trajectory_tools ravon::test_support LABELS data CORES 1)

# Renders ~156 frames with Mesa's llvmpipe (~10 s in a normal build; label sim).
ravon_add_test(vo_sim_tests SOURCES sim_track_test.cpp
  LINKS ravon::vo ravon::mocks_sim ravon_trajectory_tools LABELS sim CORES 1)

# The VO's own parallel chunks: the same result on one thread and on two (and under TSan, on real workers).
ravon_add_test(vo_thread_tests SOURCES thread_count_test.cpp LINKS vo_test_synthetic ravon::vo LABELS threaded CORES 2)
