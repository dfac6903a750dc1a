include(RavonPrecompiledHeaders)

# Common compile settings for every ravon target: warnings (as errors unless RAVON_WERROR=OFF).
function(ravon_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough)
  # GCC 12 reports std::string's inlined copies as overruns (GCC bugs 105329, 105651, fixed in 13); a
  # real overrun is ASan's to find, in the asan preset.
  target_compile_options(${target} PRIVATE
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-array-bounds
    -Wno-stringop-overflow -Wno-stringop-overread -Wno-restrict>)
  # GCC's -O2 vectorises only loops whose trip count it knows; the per-pixel loops (Harris response) need
  # its dynamic cost model. Every target gets it, the precompiled header included: a target that uses the
  # header takes its optimisation options from it, so the flag on one target alone is silently dropped.
  # Vectorising reorders no arithmetic (no reductions without -ffast-math), so results stay bit-identical.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
  # In a unity build the main file is the generated one, so GCC takes a source file's anonymous namespace
  # for a header's and warns on every class that uses a type from it (-Wsubobject-linkage).
  if(CMAKE_UNITY_BUILD)
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
    # One batch per target (none has more sources): the template instantiations its files share (Eigen,
    # fmt, GoogleTest) compile once. mocks_sim's 17 files took 14 s in CMake's batches of 8, 9 s in one.
    set_target_properties(${target} PROPERTIES UNITY_BUILD_BATCH_SIZE 24)
  endif()
  if(RAVON_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  ravon_use_precompiled_headers(${target})
endfunction()

# A library of one layer: ravon_add_library(NAME hal SOURCES ... [INTERFACE]) creates ravon_hal and ravon::hal,
# with <folder>/include as its public include directory.
function(ravon_add_library)
  cmake_parse_arguments(ARG "INTERFACE" "NAME;FOLDER" "SOURCES" ${ARGN})
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set(target ravon_${ARG_NAME})
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${ARG_FOLDER}/include)
  else()
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${ARG_FOLDER}/include)
    ravon_target_defaults(${target})
  endif()
  add_library(ravon::${ARG_NAME} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY RAVON_LIBRARIES ${target})
endfunction()

# A GoogleTest binary registered with ctest:
#   ravon_add_test(NAME SOURCES ... LINKS ... [LABELS ...] [SERIAL] [CORES n]).
# The test presets give ctest RAVON_TEST_SLOTS_PER_CORE slots per core (CMakePresets.json: the default
# preset 2, so jobs 4 on the 2-core CI machine). Most tests wait on real time, sockets or child processes
# and take one slot; CORES n marks a binary whose tests keep n cores busy (a VO run as fast as it goes),
# which takes n cores' slots. Under a sanitizer even the waiting tests compute several times as much, so
# the sanitizer presets give one slot per core (jobs 2). SERIAL marks a binary whose tests judge real-time
# figures (latency, throughput, microsecond scatter) that other tests' load would move: they run alone.
# Slow tests start first, so that the longest runs do not end the test run alone.
set(RAVON_TEST_SLOTS_PER_CORE 2 CACHE STRING "ctest slots per core that the test presets' jobs assume")
function(ravon_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "CORES" "SOURCES;LINKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ravon_target_defaults(${name})
  # A test's own code is glue around the libraries it tests, which keep -O2: at -O1 it compiles a fifth
  # faster (gcc and clang alike), and __OPTIMIZE__ stays defined, so the precompiled header still fits.
  target_compile_options(${name} PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O1>)
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} ravon::test_support GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RAVON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # TSan runs the threaded parts' own tests; the slow end-to-end runs (VO over whole drives) stay in the
  # normal and ASan builds, where they take a minute rather than a quarter of an hour.
  if("threaded" IN_LIST ARG_LABELS AND NOT "slow" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY RAVON_THREADED_TESTS ${name})
  endif()
  # The asan preset builds only the binaries of the tests it runs: its test preset leaves out these labels.
  set(runs_under_asan TRUE)
  foreach(label IN ITEMS slow timing display)
    if(label IN_LIST ARG_LABELS)
      set(runs_under_asan FALSE)
    endif()
  endforeach()
  if(runs_under_asan)
    set_property(GLOBAL APPEND PROPERTY RAVON_ASAN_TESTS ${name})
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS
                       PROPERTIES ENVIRONMENT "RAVON_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
  # gtest_discover_tests passes its PROPERTIES through unquoted, so a list of labels would lose all but
  # the first; the labels (and the scheduling properties) go on the discovered tests from a file ctest
  # reads after the discovered list.
  set(properties "")
  if(ARG_LABELS)
    string(APPEND properties " LABELS \"${ARG_LABELS}\"")
  endif()
  if(ARG_SERIAL)
    string(APPEND properties " RUN_SERIAL TRUE")
  endif()
  if(ARG_CORES)
    math(EXPR slots "${ARG_CORES} * ${RAVON_TEST_SLOTS_PER_CORE}")
    string(APPEND properties " PROCESSORS ${slots}")
  endif()
  if("slow" IN_LIST ARG_LABELS)
    string(APPEND properties " COST 1000")
  endif()
  if(properties)
    set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    # A binary the build left out (the asan preset builds only what it runs) has gtest's placeholder
    # ${name}_NOT_BUILT instead of its tests: it gets the labels too, so that the same filter leaves it out.
    file(WRITE ${label_file}
         "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES${properties})\n"
         "else()\n  set_tests_properties(${name}_NOT_BUILT PROPERTIES${properties})\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
  endif()
endfunction()
