# Cyclone DDS transport: conversions, every type through a real participant on loopback, and
# ravon-odom-node in a child process. The DDS tests read drivers/dds/config/loopback.xml.
ravon_add_test(dds_conversion_tests SOURCES conversion_test.cpp stream_gap_detector_test.cpp
               occupancy_grid_conversion_test.cpp LINKS ravon::dds)

ravon_add_test(dds_loopback_tests SOURCES round_trip_test.cpp occupancy_grid_test.cpp LINKS ravon::dds ravon::timesync
               LABELS threaded)

ravon_add_test(dds_two_process_tests SOURCES two_process_test.cpp child_process.cpp LINKS ravon::dds ravon::timesync
               LABELS threaded)
target_compile_definitions(dds_two_process_tests PRIVATE RAVON_ODOM_NODE="$<TARGET_FILE:ravon-odom-node>")
add_dependencies(dds_two_process_tests ravon-odom-node)

# ravon-odom-node --source sim in a child process; the same VO with its odometry over DDS and in process.
ravon_add_test(dds_remote_odometry_vo_tests SOURCES remote_odometry_vo_test.cpp child_process.cpp
               LINKS ravon::odometry_input ravon::mocks_sim ravon::mocks_can ravon::vo ravon::dds_keystore
               LABELS threaded slow CORES 1)
target_compile_definitions(dds_remote_odometry_vo_tests PRIVATE RAVON_ODOM_NODE="$<TARGET_FILE:ravon-odom-node>")
add_dependencies(dds_remote_odometry_vo_tests ravon-odom-node)

# Every writer against a ROS 2 default reader and a SensorDataQoS one, and a reliable reader that stalls.
ravon_add_test(dds_qos_tests SOURCES qos_test.cpp LINKS ravon::dds LABELS threaded SERIAL)
add_subdirectory(ros2_reader)

# DDS Security: enclaves of a keystore, real secured participants, ravon-odom-node and ravon-vo secured in
# child processes, and the loopback traffic captured (a raw socket: the capture is skipped without root).
ravon_add_test(dds_security_tests SOURCES security_test.cpp child_process.cpp
               LINKS ravon::dds_keystore ravon::timesync LABELS threaded)
target_compile_definitions(dds_security_tests PRIVATE RAVON_ODOM_NODE="$<TARGET_FILE:ravon-odom-node>"
                           RAVON_VO="$<TARGET_FILE:ravon-vo>")
add_dependencies(dds_security_tests ravon-odom-node ravon-vo)

# The DDS Security keystore: what it writes, each refusal of a bad enclave, and the ravon-keystore program.
ravon_add_test(dds_keystore_tests SOURCES keystore_test.cpp permissions_xml_test.cpp ravon_keystore_app_test.cpp
               LINKS ravon::dds_keystore)
target_compile_definitions(dds_keystore_tests PRIVATE RAVON_KEYSTORE="$<TARGET_FILE:ravon-keystore>")
add_dependencies(dds_keystore_tests ravon-keystore)
