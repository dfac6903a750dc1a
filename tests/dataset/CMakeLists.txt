ravon_add_test(dataset_tests
  SOURCES text_test.cpp image_files_test.cpp kitti_test.cpp euroc_test.cpp opencv_stereo_calibration_test.cpp real_data_test.cpp
  LINKS ravon::mocks_dataset opencv_core opencv_imgcodecs ravon::test_support)
ravon_add_test(dataset_playback_tests
  SOURCES playback_test.cpp
  LINKS ravon::mocks_dataset opencv_core opencv_imgcodecs
  LABELS threaded)
