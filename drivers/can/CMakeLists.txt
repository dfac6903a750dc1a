# ravon::can: CAN buses (SocketCAN, SLCAN, one bus shared in a process), the encoder DSP and pan/tilt unit protocols and wheel kinematics.
ravon_add_library(NAME can FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/dsp_codec.cpp
    src/dsp_decoder.cpp
    src/frame_fields.cpp
    src/ptu_codec.cpp
    src/ptu_decoder.cpp
    src/shared_can_bus.cpp
    src/slcan_bus.cpp
    src/slcan_protocol.cpp
    src/socketcan_bus.cpp
    src/wheel_geometry.cpp
    src/wheel_odometry.cpp)
target_link_libraries(ravon_can PUBLIC ravon::hal PRIVATE Eigen3::Eigen)
# The protocols' written form, for tests and tools that read it.
set(RAVON_DSP_DBC ${CMAKE_CURRENT_SOURCE_DIR}/src/ravon_dsp.dbc CACHE INTERNAL "The encoder DSP's DBC file")
set(RAVON_PTU_DBC ${CMAKE_CURRENT_SOURCE_DIR}/src/ravon_ptu.dbc CACHE INTERNAL "The pan/tilt unit's DBC file")
