# ravon-kitti-filter: issue 9 on real images. The KITTI excerpt with pasted moving disturbers, the odometry
# filter off and on, the wheel odometry derived from the ground truth (README.md).
add_library(ravon_kitti_filter_core STATIC derived_odometry.cpp pasted_disturbers.cpp kitti_run.cpp
  kitti_output.cpp)
ravon_target_defaults(ravon_kitti_filter_core)
target_include_directories(ravon_kitti_filter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ravon_kitti_filter_core PUBLIC ravon::vo ravon::mocks_dataset ravon_trajectory_tools
  opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(ravon-kitti-filter main.cpp)
ravon_target_defaults(ravon-kitti-filter)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-kitti-filter PRIVATE ravon_kitti_filter_core CLI11::CLI11 spdlog::spdlog)
