add_executable(ravon-sim main.cpp sim_recorder.cpp)
ravon_target_defaults(ravon-sim)
target_link_libraries(ravon-sim PRIVATE ravon::mocks CLI11::CLI11 spdlog::spdlog)
