# ravon::dds: Cyclone DDS transport of odometry, VO poses, status and the local map between the vehicle's
# computers.
# The message types mirror ROS 2's (README.md); idlc compiles them into C in the build.
find_package(CycloneDDS REQUIRED)

set(RAVON_DDS_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl)
file(GLOB_RECURSE ravon_dds_idl_files CONFIGURE_DEPENDS ${RAVON_DDS_IDL_DIR}/*.idl)
idlc_generate(TARGET ravon_dds_idl_generated FILES ${ravon_dds_idl_files} BASE_DIR ${RAVON_DDS_IDL_DIR}
              INCLUDES ${RAVON_DDS_IDL_DIR} WARNINGS no-implicit-extensibility)

# The generated C is compiled on its own, without the project's warning flags (it is not our code).
get_target_property(ravon_dds_idl_sources ravon_dds_idl_generated INTERFACE_SOURCES)
list(FILTER ravon_dds_idl_sources INCLUDE REGEX "\\.c$")
add_library(ravon_dds_idl STATIC ${ravon_dds_idl_sources})
add_dependencies(ravon_dds_idl ravon_dds_idl_generated_generate)
target_include_directories(ravon_dds_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ravon_dds_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(ravon_dds_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

ravon_add_library(NAME dds FOLDER ${CMAKE_CURRENT_SOURCE_DIR} SOURCES
  src/entity.cpp
  src/participant.cpp
  src/qos.cpp
  src/topic_names.cpp
  src/ros_time.cpp
  src/quaternion.cpp
  src/odometry_conversion.cpp
  src/vo_pose_conversion.cpp
  src/status_conversion.cpp
  src/stream_gap_detector.cpp
  src/odometry_publisher.cpp
  src/odometry_subscriber.cpp
  src/vo_publisher.cpp
  src/occupancy_grid.cpp
  src/occupancy_grid_conversion.cpp
  src/occupancy_grid_publisher.cpp)
target_link_libraries(ravon_dds PUBLIC ravon::hal ravon_dds_idl CycloneDDS::ddsc)

# Debian installs Cyclone's DDS Security plugins (authentication, access control, cryptography) in a
# folder of their own beside libddsc, which is not on the loader's path: participants name them in full.
find_file(RAVON_DDS_SECURITY_AUTH_PLUGIN libdds_security_auth.so PATH_SUFFIXES libddsc0debian
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib NO_DEFAULT_PATH)
if(NOT RAVON_DDS_SECURITY_AUTH_PLUGIN)
  message(FATAL_ERROR "Cyclone DDS's security plugins are missing (Debian package libddsc0debian)")
endif()
get_filename_component(ravon_dds_security_plugin_dir ${RAVON_DDS_SECURITY_AUTH_PLUGIN} DIRECTORY)
set_source_files_properties(src/participant.cpp PROPERTIES COMPILE_DEFINITIONS
                            RAVON_DDS_SECURITY_PLUGIN_DIR="${ravon_dds_security_plugin_dir}")

add_subdirectory(keystore)
