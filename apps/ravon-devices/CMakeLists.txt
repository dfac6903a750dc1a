# ravon-devices: list the devices a rig would use and what is missing.
add_executable(ravon-devices main.cpp)
target_link_libraries(ravon-devices PRIVATE ravon::aravis ravon::usb CLI11::CLI11)
ravon_target_defaults(ravon-devices)
# GCC 12 sees a null dereference in CLI11's inlined string splitting (a false positive in the header).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
