add_executable(ravon-keystore main.cpp commands.cpp)
ravon_target_defaults(ravon-keystore)
# GCC 12 reports a false "potential null pointer dereference" inside CLI11's header-only string splitting.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-keystore PRIVATE ravon::dds_keystore CLI11::CLI11 spdlog::spdlog)
