# One library per driver family: ravon::aravis, ravon::can, ravon::usb, ravon::dds (the network transport between the vehicle's computers).
add_subdirectory(aravis)
add_subdirectory(can)
add_subdirectory(usb)
add_subdirectory(dds)
