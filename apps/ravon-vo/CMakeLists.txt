# ravon-vo: the stereo visual odometry on any source (a rig file, the simulated world, KITTI, ASL), with the
# rig's wheel odometry, as a threaded pipeline. The library is what the tests drive in process.
add_library(ravon_vo_app STATIC pipeline_run.cpp rig_setup.cpp outputs.cpp camera_source.cpp dataset_source.cpp
  sim_source.cpp real_time_pacer.cpp frame_log.cpp covariance_log.cpp published_odometry.cpp vo_status_report.cpp vo_publication.cpp
  live_view.cpp live_top_view.cpp live_controls.cpp status_text.cpp map_mailbox.cpp map_log.cpp map_stage.cpp)
ravon_target_defaults(ravon_vo_app)
target_include_directories(ravon_vo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ravon_vo_app PUBLIC ravon::vo ravon::vo_local_map ravon::pipeline ravon::odometry_input ravon::rig ravon::aravis
  ravon::timesync ravon::mocks_dataset ravon::mocks_recording ravon::mocks_sim ravon::mocks_can ravon::dds_keystore ravon_trajectory_tools spdlog::spdlog
  opencv_highgui opencv_imgcodecs)

add_executable(ravon-vo main.cpp)
ravon_target_defaults(ravon-vo)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-vo PRIVATE ravon_vo_app CLI11::CLI11)
