# ravon::rig: the rig configuration (one YAML file describing cameras, CAN, wheels, time and VO settings).
add_library(
  ravon_rig STATIC
  src/yaml_section.cpp
  src/rig_config.cpp
  src/source_section.cpp
  src/camera_section.cpp
  src/calibration_section.cpp
  src/can_section.cpp
  src/mounting.cpp
  src/extrinsics_section.cpp
  src/head_section.cpp
  src/sim_head_section.cpp
  src/time_section.cpp
  src/vo_section.cpp
  src/dds_section.cpp
  src/map_section.cpp
  src/simulated_rig.cpp)
add_library(ravon::rig ALIAS ravon_rig)
target_include_directories(ravon_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_rig PUBLIC yaml-cpp ravon::hal ravon::aravis ravon::can ravon::vo ravon::vo_local_map ravon::timesync ravon::mocks)
ravon_target_defaults(ravon_rig)
