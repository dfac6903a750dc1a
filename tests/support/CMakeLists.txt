# Helpers shared by the test and benchmark programs (header-only).
add_library(ravon_test_support INTERFACE)
target_include_directories(ravon_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(ravon_test_support INTERFACE
  RAVON_SHARED_DATA_DEFAULT="${PROJECT_SOURCE_DIR}/../shared/data")
add_library(ravon::test_support ALIAS ravon_test_support)
