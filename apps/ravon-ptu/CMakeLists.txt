# ravon-ptu: the bench tool that shows the pan/tilt unit's state and sends it commands.
add_executable(ravon-ptu main.cpp ptu_bus.cpp ptu_monitor.cpp ptu_session.cpp)
ravon_target_defaults(ravon-ptu)
# GCC 12 reports a false "potential null pointer dereference" inside CLI11's header-only string splitting.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-ptu PRIVATE ravon::can ravon::rig CLI11::CLI11 spdlog::spdlog)
