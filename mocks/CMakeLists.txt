# ravon::mocks: devices that implement the hal interfaces without hardware. Each subfolder builds one
# part as ravon::mocks_<part> (ravon_add_library(NAME mocks_<part> FOLDER ${PROJECT_SOURCE_DIR}/mocks ...))
# and ravon::mocks links them all.
add_library(ravon_mocks INTERFACE)
add_library(ravon::mocks ALIAS ravon_mocks)
set_property(GLOBAL APPEND PROPERTY RAVON_LIBRARIES ravon_mocks)

file(GLOB mock_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part IN LISTS mock_parts)
  if(IS_DIRECTORY ${part} AND EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
    get_filename_component(name ${part} NAME)
    if(TARGET ravon_mocks_${name})
      target_link_libraries(ravon_mocks INTERFACE ravon_mocks_${name})
    endif()
  endif()
endforeach()
