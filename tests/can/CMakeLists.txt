ravon_add_test(can_codec_tests SOURCES dsp_codec_test.cpp dsp_decoder_test.cpp ptu_codec_test.cpp ptu_decoder_test.cpp
               dbc_test.cpp LINKS ravon::can)
target_compile_definitions(can_codec_tests PRIVATE RAVON_DSP_DBC="${RAVON_DSP_DBC}" RAVON_PTU_DBC="${RAVON_PTU_DBC}")
ravon_add_test(can_kinematics_tests SOURCES wheel_odometry_test.cpp LINKS ravon::can)
ravon_add_test(can_slcan_protocol_tests SOURCES slcan_protocol_test.cpp LINKS ravon::can)
ravon_add_test(can_slcan_pty_tests SOURCES slcan_bus_test.cpp LINKS ravon::can LABELS threaded)
ravon_add_test(can_mock_tests SOURCES scripted_can_bus_test.cpp slcan_pty_adapter_test.cpp LINKS ravon::mocks_can
               LABELS threaded)
# One bus shared by the DSP's and the pan/tilt unit's consumers in one process.
ravon_add_test(can_shared_bus_tests SOURCES shared_can_bus_test.cpp LINKS ravon::mocks_can LABELS threaded)

# SocketCAN against the real kernel stack. The host's kernel has no AF_CAN, so run-vm-test.sh boots a
# small VM (Debian's kernel, BusyBox, vcan) and runs this static test binary inside it.
if(RAVON_SANITIZE STREQUAL "")
  add_executable(can_socketcan_vm_tests vm/socketcan_vm_test.cpp)
  ravon_target_defaults(can_socketcan_vm_tests)
  target_link_libraries(can_socketcan_vm_tests PRIVATE ravon::can GTest::gtest_main)
  target_link_options(can_socketcan_vm_tests PRIVATE -static)
  add_test(NAME can_socketcan_vm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vm/run-vm-test.sh $<TARGET_FILE:can_socketcan_vm_tests>
                   ${CMAKE_BINARY_DIR}/can-vm --gtest_color=no)
else()
  add_test(NAME can_socketcan_vm
           COMMAND bash -c "echo 'SKIPPED: the SocketCAN VM test needs a static binary, which the ${RAVON_SANITIZE} sanitizer cannot link; it runs in the default preset'; exit 77")
endif()
# The VM emulates its CPU: a core busy for the whole test (ctest's slots: RavonTargetDefaults.cmake).
set_tests_properties(can_socketcan_vm PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 300
                     PROCESSORS ${RAVON_TEST_SLOTS_PER_CORE})
ravon_add_test(can_end_to_end_tests SOURCES end_to_end_test.cpp LINKS ravon::mocks_can)
ravon_add_test(can_sim_end_to_end_tests SOURCES sim_end_to_end_test.cpp LINKS ravon::mocks_can ravon::mocks_sim)
ravon_add_test(can_ravon_odom_tests SOURCES ravon_odom_app_test.cpp LINKS ravon::can ravon::mocks_recording)
target_compile_definitions(can_ravon_odom_tests PRIVATE RAVON_ODOM_BINARY="$<TARGET_FILE:ravon-odom>")
add_dependencies(can_ravon_odom_tests ravon-odom)
# 8000 foreign frames a second beside the DSP's samples, through SLCAN on a pty into CanSource.
ravon_add_test(can_flood_tests SOURCES can_flood_test.cpp LINKS ravon::odometry_input ravon::mocks_can
               LABELS threaded)
