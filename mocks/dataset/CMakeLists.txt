ravon_add_library(NAME mocks_dataset FOLDER ${PROJECT_SOURCE_DIR}/mocks
  SOURCES
    text.cpp
    transform_math.cpp
    image_files.cpp
    stereo_pairing.cpp
    kitti_parsers.cpp
    kitti_sequence.cpp
    asl_camera_files.cpp
    trajectory_files.cpp
    euroc_sequence.cpp
    opencv_stereo_calibration.cpp
    load_stereo_dataset.cpp
    playback_stereo_camera.cpp)
target_link_libraries(ravon_mocks_dataset
  PUBLIC ravon::hal
  PRIVATE opencv_core opencv_imgcodecs Eigen3::Eigen yaml-cpp)
