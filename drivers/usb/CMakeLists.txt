# ravon::usb: libusb-based discovery of the USB devices a rig uses (USB3 Vision cameras, CAN adapters).
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

ravon_add_library(NAME usb FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/classify.cpp
    src/usb_discovery.cpp)
target_link_libraries(ravon_usb PUBLIC ravon::hal PRIVATE PkgConfig::LIBUSB)
