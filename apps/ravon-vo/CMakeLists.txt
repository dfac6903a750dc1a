# ravon-vo: the stereo visual odometry on the simulated world, a KITTI sequence or an ASL recording.
add_executable(ravon-vo main.cpp dataset_source.cpp sim_source.cpp frame_log.cpp)
ravon_target_defaults(ravon-vo)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-vo PRIVATE ravon::vo ravon::mocks_dataset ravon::mocks_sim ravon_trajectory_tools
  CLI11::CLI11 spdlog::spdlog)
