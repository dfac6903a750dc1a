ravon_add_library(NAME hal SOURCES src/image.cpp src/to_string.cpp)
target_link_libraries(ravon_hal PUBLIC tl::expected)
