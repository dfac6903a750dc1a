add_executable(ravon-clock-eval main.cpp synthetic_stream.cpp synthetic_report.cpp csv_stream.cpp csv_report.cpp
                                stream_score.cpp)
ravon_target_defaults(ravon-clock-eval)
# GCC 12 reports a false "potential null pointer dereference" inside CLI11's header-only string splitting.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(ravon-clock-eval PRIVATE ravon::timesync CLI11::CLI11 spdlog::spdlog)
