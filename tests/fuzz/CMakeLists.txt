# Fuzz targets: each is one LLVMFuzzerTestOneInput over a parser. Two ways to build them:
#  - the default and tsan presets link them with replay_main.cpp and ctest feeds them the seed corpus and
#    the crash regressions (tests/fuzz/corpus/<name>/), so a fixed crash stays fixed under gcc and TSan;
#  - the asan preset (clang, RAVON_FUZZ=ON) links libFuzzer and `ctest --preset fuzz` runs each for
#    RAVON_FUZZ_SECONDS; libFuzzer reads the corpus first, so the regressions are replayed there too.
set(RAVON_FUZZ_SECONDS 10 CACHE STRING "How long ctest fuzzes each target (RAVON_FUZZ=ON)")

# libFuzzer's coverage feedback comes from the parser libraries a target links, so those are instrumented
# (harmless for the other tests that link them); the rest of the build is not. Clang refuses a
# precompiled header built without the instrumentation, so these compile without it.
function(ravon_instrument_for_fuzzing target)
  get_target_property(real ${target} ALIASED_TARGET)
  if(NOT real)
    set(real ${target})
  endif()
  target_compile_options(${real} PRIVATE -fsanitize=fuzzer-no-link)
  set_target_properties(${real} PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
endfunction()

function(ravon_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(RAVON_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCES})
    ravon_instrument_for_fuzzing(fuzz_${name})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    foreach(library IN LISTS ARG_LINKS)
      ravon_instrument_for_fuzzing(${library})
    endforeach()
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz.${name}
             COMMAND fuzz_${name} -max_total_time=${RAVON_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${name}- ${work} ${corpus})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
    add_dependencies(ravon_fuzzers fuzz_${name})
  else()
    add_executable(fuzz_${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND fuzz_${name} ${corpus})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz_replay)
  endif()
  ravon_target_defaults(fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LINKS})
endfunction()

if(RAVON_FUZZ)
  add_custom_target(ravon_fuzzers)
endif()

ravon_add_fuzzer(rig_yaml SOURCES rig_yaml_fuzz.cpp LINKS ravon::rig)
ravon_add_fuzzer(dsp_codec SOURCES dsp_codec_fuzz.cpp LINKS ravon::can)
ravon_add_fuzzer(ptu_codec SOURCES ptu_codec_fuzz.cpp LINKS ravon::can)
ravon_add_fuzzer(slcan_line SOURCES slcan_line_fuzz.cpp LINKS ravon::can)
ravon_add_fuzzer(kitti SOURCES kitti_fuzz.cpp LINKS ravon::mocks_dataset)
ravon_add_fuzzer(euroc SOURCES euroc_fuzz.cpp LINKS ravon::mocks_dataset)
ravon_add_fuzzer(recording SOURCES recording_fuzz.cpp LINKS ravon::mocks_recording)

ravon_add_fuzzer(permissions_xml SOURCES permissions_xml_fuzz.cpp LINKS ravon::dds_keystore)
