execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DRAVON_MODULES=${MODULES}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "configure succeeded, but vo links a driver and must be refused")
endif()
if(NOT err MATCHES "Layer rule broken: ravon_vo \\(vo\\) links ravon_can")
  message(FATAL_ERROR "configure failed for another reason:\n${err}")
endif()
message(STATUS "refused as expected")
