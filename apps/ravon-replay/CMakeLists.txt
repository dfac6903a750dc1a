# ravon-replay: a recording through the mocks into the odometry pipeline, or out to the bench (fake GigE
# cameras, CAN onto SocketCAN, SLCAN or an SLCAN adapter emulated on a pty) with the original timing.
add_library(ravon_replay_core STATIC src/can_player.cpp src/pipeline_replay.cpp)
target_include_directories(ravon_replay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_replay_core
  PUBLIC ravon::can ravon::vo ravon::mocks_recording ravon::mocks_can
  PRIVATE ravon::mocks_sim spdlog::spdlog)
ravon_target_defaults(ravon_replay_core)

add_executable(ravon-replay src/main.cpp)
target_link_libraries(ravon-replay PRIVATE ravon_replay_core ravon::rig CLI11::CLI11 spdlog::spdlog)
ravon_target_defaults(ravon-replay)
add_dependencies(ravon-replay ravon-fake-stereo)
# GCC 12 sees a null dereference inside CLI11's header (CLI::detail::split) that is not there.
set_source_files_properties(src/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
