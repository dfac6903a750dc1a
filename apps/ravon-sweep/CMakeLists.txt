# ravon-sweep: the disturber sweep (issue 9): drift, ATE, failures and wrong-flow precision/recall against
# disturber coverage, with the odometry filter off and on (and a perfect-classifier control), on the
# simulated world.
add_library(ravon_sweep_core STATIC map_score.cpp sim_head.cpp sim_odometry.cpp sweep_run.cpp sweep_output.cpp sweep_plot.cpp)
ravon_target_defaults(ravon_sweep_core)
target_include_directories(ravon_sweep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ravon_sweep_core PUBLIC ravon::vo ravon::vo_local_map ravon::mocks_sim ravon::mocks_can ravon::can ravon::timesync
  ravon::odometry_input ravon_trajectory_tools opencv_imgcodecs PRIVATE ravon::plots)

add_executable(ravon-sweep main.cpp)
ravon_target_defaults(ravon-sweep)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-sweep PRIVATE ravon_sweep_core ravon::plots CLI11::CLI11 spdlog::spdlog)
