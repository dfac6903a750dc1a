# ravon-eval: trajectory metrics against ground truth, and plots of the errors drawn by gnuplot.
# The metrics and trajectory files are a small library that ravon-vo, the two disturber sweeps and the vo
# regression tests share, with the sweeps' oracle control (mask_oracle) and the top view.
add_library(ravon_trajectory_tools STATIC trajectory_metrics.cpp trajectory_io.cpp top_view_axes.cpp
  top_view_plot.cpp metrics_report.cpp mask_oracle.cpp)
ravon_target_defaults(ravon_trajectory_tools)
target_include_directories(ravon_trajectory_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ravon_trajectory_tools PUBLIC ravon::hal ravon::vo Eigen3::Eigen opencv_core
  PRIVATE ravon::mocks_dataset ravon::plots)

# The plots that only ravon-eval draws (eval_plots.hpp).
add_library(ravon_eval_plots STATIC eval_plots.cpp trajectory_error_plot.cpp error_timeline_plot.cpp
  segment_plot.cpp)
ravon_target_defaults(ravon_eval_plots)
target_link_libraries(ravon_eval_plots PUBLIC ravon_trajectory_tools PRIVATE ravon::plots)

add_executable(ravon-eval main.cpp)
ravon_target_defaults(ravon-eval)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-eval PRIVATE ravon_eval_plots ravon::plots CLI11::CLI11)
