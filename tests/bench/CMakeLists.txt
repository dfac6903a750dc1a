# Google Benchmark programs: built with the project, run by hand (speed is measured, not asserted in ctest).
# Add one line per program: ravon_add_benchmark(NAME SOURCES a_bench.cpp LINKS ravon::vo)
# Timings under a sanitizer mean nothing: the sanitizer presets do not build them.
if(NOT RAVON_SANITIZE STREQUAL "")
  return()
endif()
find_package(benchmark REQUIRED)

function(ravon_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ravon_target_defaults(${name})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LINKS})
  target_compile_definitions(${name} PRIVATE RAVON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
ravon_add_benchmark(vo_bench SOURCES vo_bench.cpp LINKS ravon::vo ravon::mocks_dataset ravon::test_support)
ravon_add_benchmark(sim_bench SOURCES sim_bench.cpp LINKS ravon::mocks_sim)
ravon_add_benchmark(aravis_stream_bench SOURCES aravis_stream_bench.cpp ../aravis/child_process.cpp LINKS ravon::aravis ravon_fake_stereo_core)
ravon_add_benchmark(timesync_bench SOURCES timesync_bench.cpp LINKS ravon::timesync)
ravon_add_benchmark(dataset_bench SOURCES dataset_bench.cpp LINKS ravon::mocks_dataset ravon::mocks_recording ravon::test_support)
ravon_add_benchmark(dds_security_bench SOURCES dds_security_bench.cpp ../dds/child_process.cpp
                    LINKS ravon::dds_keystore ravon::timesync ravon::test_support)
target_include_directories(dds_security_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
add_dependencies(dds_security_bench ravon-odom-node)
