# A subscriber as a ROS 2 user would write one, from the public .msg definitions alone: its IDL (idl/, in the
# form rosidl_generator_dds_idl gives) is compiled here, and it links neither ravon::dds nor its types. It
# reads ravon-vo's /vo/odom and /tf and ravon-odom-node's /odom, both run as child processes.
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET ros2_reader_idl_generated FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/builtin_interfaces/msg/Time.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/std_msgs/msg/Header.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Point.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Vector3.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Quaternion.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Pose.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/PoseWithCovariance.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Twist.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/TwistWithCovariance.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/Transform.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/geometry_msgs/msg/TransformStamped.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav_msgs/msg/Odometry.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/tf2_msgs/msg/TFMessage.idl
  BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
  WARNINGS no-implicit-extensibility)
get_target_property(ros2_reader_idl_sources ros2_reader_idl_generated INTERFACE_SOURCES)
list(FILTER ros2_reader_idl_sources INCLUDE REGEX "\\.c$")
add_library(ros2_reader_idl STATIC ${ros2_reader_idl_sources})
add_dependencies(ros2_reader_idl ros2_reader_idl_generated_generate)
target_include_directories(ros2_reader_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ros2_reader_idl PUBLIC CycloneDDS::ddsc)

ravon_add_test(dds_ros2_reader_tests SOURCES ros2_reader_test.cpp LINKS ros2_reader_idl LABELS threaded slow CORES 1)
add_dependencies(dds_ros2_reader_tests ravon-vo ravon-odom-node)
target_compile_definitions(dds_ros2_reader_tests PRIVATE RAVON_VO_BINARY="$<TARGET_FILE:ravon-vo>"
  RAVON_ODOM_NODE_BINARY="$<TARGET_FILE:ravon-odom-node>")
