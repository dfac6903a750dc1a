# ravon::timesync: device clocks onto system time, odometry and camera-head histories, the pan/tilt chain,
# pairing, chrony health.
ravon_add_library(NAME timesync SOURCES
  src/counter_unwrapper.cpp
  src/lower_envelope.cpp
  src/clock_mapper.cpp
  src/se2.cpp
  src/lookup_status.cpp
  src/odometry_history.cpp
  src/head_kinematics.cpp
  src/head_pose_history.cpp
  src/frame_pairer.cpp
  src/chrony_tracking.cpp
  src/chrony_monitor.cpp
  src/system_clock.cpp
  src/system_clock_step_detector.cpp)
target_link_libraries(ravon_timesync PUBLIC ravon::hal Eigen3::Eigen)
