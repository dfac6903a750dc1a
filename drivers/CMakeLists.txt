# One library per driver family: ravon::aravis, ravon::can, ravon::usb.
add_subdirectory(aravis)
add_subdirectory(can)
add_subdirectory(usb)
