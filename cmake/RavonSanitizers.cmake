# RAVON_SANITIZE=address gives ASan+UBSan, RAVON_SANITIZE=thread gives TSan; applied to every target.
if(RAVON_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(RAVON_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT RAVON_SANITIZE STREQUAL "")
  message(FATAL_ERROR "RAVON_SANITIZE must be empty, 'address' or 'thread', not '${RAVON_SANITIZE}'")
endif()

# RAVON_FUZZ=ON (the asan preset): the fuzz targets link libFuzzer instead of the corpus replayer, and the
# parser libraries they link get libFuzzer's coverage instrumentation (tests/fuzz/CMakeLists.txt).
option(RAVON_FUZZ "Build the libFuzzer targets (needs clang and RAVON_SANITIZE=address)" OFF)
if(RAVON_FUZZ AND NOT (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND RAVON_SANITIZE STREQUAL "address"))
  message(FATAL_ERROR "RAVON_FUZZ=ON needs clang and RAVON_SANITIZE=address (cmake --preset asan)")
endif()
