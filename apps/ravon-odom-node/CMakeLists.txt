# ravon-odom-node: publishes wheel odometry over Cyclone DDS (nav_msgs/Odometry on rt/odom) for the
# computers that run the visual odometry.
add_executable(ravon-odom-node main.cpp synthetic_drive.cpp synthetic_source.cpp mock_dsp.cpp sim_source.cpp)
target_link_libraries(ravon-odom-node PRIVATE ravon::odometry_input ravon::dds ravon::dds_keystore ravon::can ravon::mocks_can ravon::mocks_sim ravon::timesync ravon::hal
                                              CLI11::CLI11 spdlog::spdlog)
ravon_target_defaults(ravon-odom-node)
