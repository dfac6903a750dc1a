# ravon::vo: frames + odometry in, pose + flow report out. Links only hal, OpenCV, Eigen and Ceres (the window).
ravon_add_library(NAME vo SOURCES
  src/correspondence.cpp
  src/disparity_offset_estimator.cpp
  src/feature_detector.cpp
  src/flow_overlay.cpp
  src/flow_prediction.cpp
  src/frame_report.cpp
  src/image_pyramid.cpp
  src/lucas_kanade.cpp
  src/odometry_delta.cpp
  src/odometry_gate.cpp
  src/params.cpp
  src/pose_refiner.cpp
  src/preemptive_ransac.cpp
  src/rectifier.cpp
  src/rigid_solver.cpp
  src/sliding_window.cpp
  src/stereo_matcher.cpp
  src/stereo_odometry.cpp
  src/temporal_tracker.cpp
  src/window_factors.cpp
  src/window_pose.cpp)
target_link_libraries(ravon_vo PUBLIC ravon::hal Eigen3::Eigen opencv_core opencv_imgproc opencv_video
  opencv_calib3d
  Ceres::ceres)
add_subdirectory(local_map)
