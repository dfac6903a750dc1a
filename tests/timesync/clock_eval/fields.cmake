# Helpers of the ravon-clock-eval tests: run the program, and read one row of its table as a list.

# Runs ravon-clock-eval with ARGN and fails unless it exits with 0; its standard output goes to OUT.
function(clock_eval OUT)
  execute_process(COMMAND ${EVAL} ${ARGN} RESULT_VARIABLE exit_code OUTPUT_VARIABLE table ERROR_VARIABLE err)
  if(NOT exit_code EQUAL 0)
    message(FATAL_ERROR "ravon-clock-eval ${ARGN} failed with ${exit_code}:\n${table}${err}")
  endif()
  set(${OUT} "${table}" PARENT_SCOPE)
endfunction()

# The fields after NAME on the row of TABLE that starts with NAME (or with a path ending in /NAME), as a list
# into OUT.
function(clock_eval_row TABLE NAME OUT)
  string(REPLACE "." "\\." pattern "${NAME}")
  if(NOT TABLE MATCHES "(^|\n)([^\n ]*/)?${pattern} +([^\n]*)")
    message(FATAL_ERROR "no row for ${NAME} in:\n${TABLE}")
  endif()
  string(REGEX REPLACE " +" ";" fields "${CMAKE_MATCH_3}")
  set(${OUT} "${fields}" PARENT_SCOPE)
endfunction()

# The CSV mode's columns after the stream's name.
set(CSV_P99 1)
set(CSV_UNMAPPED 6)
set(CSV_OUTLIERS 7)
set(CSV_RESETS 8)
set(CSV_BEYOND 9)
