ravon_add_test(kitti_filter_tests SOURCES derived_odometry_test.cpp pasted_disturbers_test.cpp
  LINKS ravon_kitti_filter_core)

# Issue 9's bar on the KITTI excerpt in ../shared/data (skipped without it): 0 and 25 % pasted coverage,
# each with the filter off and on; ~30 s in a normal build, so it carries the `slow` label.
ravon_add_test(kitti_filter_data_tests SOURCES kitti_filter_regression_test.cpp
  LINKS ravon_kitti_filter_core ravon::test_support LABELS slow data CORES 1)
