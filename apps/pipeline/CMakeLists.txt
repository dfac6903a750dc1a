# ravon::pipeline: what a threaded program is built from: bounded queues that count what they drop, stage
# threads, latency statistics and clean stopping on SIGINT/SIGTERM.
add_library(ravon_pipeline STATIC src/latency_stats.cpp src/stop_signal.cpp)
add_library(ravon::pipeline ALIAS ravon_pipeline)
target_include_directories(ravon_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(ravon_pipeline PUBLIC Threads::Threads)
ravon_target_defaults(ravon_pipeline)
