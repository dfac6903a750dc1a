# ravon::mocks_can: a scripted CAN bus with faults on purpose, the encoder DSP and the pan/tilt unit on it, and
# an SLCAN adapter emulated on a pty.
ravon_add_library(NAME mocks_can FOLDER ${PROJECT_SOURCE_DIR}/mocks SOURCES scripted_can_bus.cpp dsp_emitter.cpp ptu_emitter.cpp
  simulated_vehicle_bus.cpp sim_wheel_geometry.cpp playback_bus.cpp slcan_pty_adapter.cpp)
target_link_libraries(ravon_mocks_can PUBLIC ravon::hal ravon::can PRIVATE ravon::mocks_recording)
