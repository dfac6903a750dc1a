# Most translation units spend half their compile time parsing the same third-party headers (GoogleTest,
# Eigen, OpenCV's core, the standard library). RAVON_PCH precompiles them once, in ravon_pch, and every
# ravon target reuses that header. -Winvalid-pch with -Werror makes a target whose flags do not fit the
# precompiled header fail loudly instead of quietly compiling without it.
option(RAVON_PCH "Precompile the common third-party headers once for every target" ON)

function(ravon_add_precompiled_headers)
  if(NOT RAVON_PCH)
    return()
  endif()
  add_library(ravon_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/precompiled_headers.cpp)
  target_link_libraries(ravon_pch PRIVATE Eigen3::Eigen opencv_core tl::expected GTest::gmock)
  # The same flags as its users: -Wpedantic alone changes what the compiler predefines.
  ravon_target_defaults(ravon_pch)
  target_precompile_headers(ravon_pch PRIVATE
    <gmock/gmock.h> <gtest/gtest.h> <Eigen/Geometry> <opencv2/core.hpp> <tl/expected.hpp>
    <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <filesystem> <fstream> <memory>
    <mutex> <optional> <span> <string> <string_view> <thread> <vector>)
endfunction()

function(ravon_use_precompiled_headers target)
  if(NOT RAVON_PCH OR NOT TARGET ravon_pch)
    return()
  endif()
  if(NOT target STREQUAL "ravon_pch")
    target_precompile_headers(${target} REUSE_FROM ravon_pch)
  endif()
  # Predefined macros must match the precompiled header's: GoogleTest's targets define GTEST_HAS_PTHREAD,
  # and -pthread (which Aravis's and GLib's flags bring) defines _REENTRANT, so every target gets both.
  target_compile_options(${target} PRIVATE -Winvalid-pch -pthread)
  target_compile_definitions(${target} PRIVATE GTEST_HAS_PTHREAD=1)
endfunction()
