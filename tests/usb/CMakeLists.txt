ravon_add_test(usb_classify_tests SOURCES classify_test.cpp LINKS ravon::usb)

# ravon-devices under umockdev-run, with USB devices emulated in user space (data/rig_devices.umockdev).
ravon_add_test(usb_devices_tests SOURCES usb_devices_test.cpp)
target_compile_definitions(usb_devices_tests PRIVATE RAVON_DEVICES="$<TARGET_FILE:ravon-devices>")
add_dependencies(usb_devices_tests ravon-devices)
