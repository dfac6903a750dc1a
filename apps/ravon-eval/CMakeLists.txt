# ravon-eval: trajectory metrics against ground truth, and a top-view plot.
# The metrics and trajectory files are a small library that ravon-vo, the two disturber sweeps and the vo
# regression tests share, with the sweeps' oracle control (mask_oracle).
add_library(ravon_trajectory_tools STATIC trajectory_metrics.cpp trajectory_io.cpp top_view_plot.cpp
  metrics_report.cpp mask_oracle.cpp)
ravon_target_defaults(ravon_trajectory_tools)
target_include_directories(ravon_trajectory_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ravon_trajectory_tools PUBLIC ravon::hal ravon::vo Eigen3::Eigen opencv_core
  PRIVATE ravon::mocks_dataset opencv_imgproc opencv_imgcodecs)

add_executable(ravon-eval main.cpp)
ravon_target_defaults(ravon-eval)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-eval PRIVATE ravon_trajectory_tools CLI11::CLI11)
