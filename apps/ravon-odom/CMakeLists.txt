# ravon-odom: the bench tool that prints the encoder DSP's decoded odometry live.
add_executable(ravon-odom main.cpp odometry_monitor.cpp)
ravon_target_defaults(ravon-odom)
# GCC 12 reports a false "potential null pointer dereference" inside CLI11's header-only string splitting.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-odom
  PRIVATE ravon::can ravon::mocks_can ravon::mocks_recording CLI11::CLI11 spdlog::spdlog)
