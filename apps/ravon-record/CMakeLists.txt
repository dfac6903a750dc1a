# ravon-record: a rig's raw streams into an ASL recording (cameras, CAN, wheel samples and odometry, the
# rig file). The library holds the recorder, the sources and the capture loop for tests and ravon-replay.
add_library(ravon_record_core STATIC src/recorder.cpp src/sources.cpp src/capture.cpp)
target_include_directories(ravon_record_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_record_core
  PUBLIC ravon::rig ravon::can ravon::mocks_recording ravon::mocks_sim
  PRIVATE ravon::aravis ravon::mocks_can ravon::mocks_dataset ravon_fake_stereo_core)
ravon_target_defaults(ravon_record_core)

add_executable(ravon-record src/main.cpp)
target_link_libraries(ravon-record PRIVATE ravon_record_core CLI11::CLI11 spdlog::spdlog)
ravon_target_defaults(ravon-record)
