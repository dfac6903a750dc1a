# ravon::aravis: the GigE Vision / USB3 Vision stereo pair on Aravis (USB3 Vision goes through Aravis's
# libusb backend with the same code).
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

ravon_add_library(NAME aravis FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/buffer_pool.cpp
    src/camera_configurator.cpp
    src/camera_link.cpp
    src/discovery.cpp
    src/frame_pairer.cpp
    src/stereo_camera.cpp
    src/to_string.cpp)
target_link_libraries(ravon_aravis PUBLIC ravon::hal PRIVATE PkgConfig::ARAVIS spdlog::spdlog)
