cmake_minimum_required(VERSION 3.25)
project(ravon VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RAVON_WERROR "Treat warnings as errors" ON)
set(RAVON_SANITIZE "" CACHE STRING "Sanitizer build: empty, 'address' (ASan+UBSan) or 'thread' (TSan)")
set_property(CACHE RAVON_SANITIZE PROPERTY STRINGS "" address thread)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RavonTargetDefaults)
include(RavonLayerRules)
include(RavonSanitizers)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d video highgui)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(tl-expected REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(octomap 1.9 REQUIRED)
find_package(PkgConfig REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
ravon_add_precompiled_headers()

add_subdirectory(hal)
add_subdirectory(timesync)
add_subdirectory(vo)
add_subdirectory(drivers)
add_subdirectory(mocks)
add_subdirectory(apps)
add_subdirectory(tests)

# The TSan preset builds only what its tests (label "threaded") need.
get_property(threaded_tests GLOBAL PROPERTY RAVON_THREADED_TESTS)
add_custom_target(ravon_threaded_tests)
add_dependencies(ravon_threaded_tests ${threaded_tests})
# The asan preset builds what its tests run: the GoogleTest binaries without a slow, timing or display
# label, the programs the plain add_test checks call, and the fuzzers.
get_property(asan_tests GLOBAL PROPERTY RAVON_ASAN_TESTS)
add_custom_target(ravon_asan_tests)
add_dependencies(ravon_asan_tests ${asan_tests})
if(TARGET ravon-clock-eval)
  add_dependencies(ravon_asan_tests ravon-clock-eval)
endif()
if(RAVON_FUZZ)
  add_dependencies(ravon_asan_tests ravon_fuzzers)
endif()

# Dependencies point down (DESIGN.md): a layer that links what it must not fails the configure step.
ravon_check_layer_rules()
