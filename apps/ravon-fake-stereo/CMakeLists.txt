# ravon-fake-stereo: the bench's camera pair (two fake GigE Vision cameras on two addresses).
pkg_check_modules(ARAVIS_FAKE REQUIRED IMPORTED_TARGET aravis-0.8)

# The server's parts, also used by the driver's tests to regenerate what the cameras send.
add_library(ravon_fake_stereo_core STATIC
  src/adapter_sender.cpp
  src/dsp_pty_server.cpp
  src/dsp_timeline.cpp
  src/fake_camera.cpp
  src/frame_library.cpp
  src/head_pty_server.cpp
  src/loopback_address.cpp
  src/served_head.cpp
  src/source.cpp
  src/synthetic_stereo_source.cpp
  src/wall_cycle.cpp)
target_include_directories(ravon_fake_stereo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_fake_stereo_core PUBLIC ravon::hal ravon::mocks_can ravon::mocks_sim
  PRIVATE ravon::can ravon::mocks_dataset ravon::mocks_recording PkgConfig::ARAVIS_FAKE)
ravon_target_defaults(ravon_fake_stereo_core)

add_executable(ravon-fake-stereo src/main.cpp)
target_link_libraries(ravon-fake-stereo PRIVATE ravon_fake_stereo_core CLI11::CLI11 spdlog::spdlog)
ravon_target_defaults(ravon-fake-stereo)
