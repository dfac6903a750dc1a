# ravon::odometry_input: wheel odometry for the VO programs. A feed thread writes every sample into a
# timesync::OdometryHistory, from the rig's CAN backend (or a replay, or the simulated DSP) or from DDS; the
# prior builder turns the history into the VO's motion prior per frame, or says why there is none; the
# wheel trajectory is written beside the VO's estimate. ravon-vo and ravon-odom-node share it. The pan/tilt
# unit's side: its source on CAN, the head feed into a timesync::HeadPoseHistory, and each frame's extrinsics.
add_library(ravon_odometry_input STATIC src/clock_health.cpp src/can_source.cpp src/head_source.cpp src/rig_source.cpp src/odometry_feed.cpp
  src/prior_builder.cpp src/wheel_trajectory.cpp src/head_feed.cpp src/head_extrinsics.cpp src/rig_head_source.cpp)
add_library(ravon::odometry_input ALIAS ravon_odometry_input)
target_include_directories(ravon_odometry_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_odometry_input PUBLIC ravon::dds ravon::can ravon::timesync ravon::vo ravon::rig
  ravon::mocks_sim ravon_trajectory_tools PRIVATE ravon::mocks_can ravon::mocks_recording spdlog::spdlog)
ravon_target_defaults(ravon_odometry_input)
