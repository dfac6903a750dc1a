# ravon-clock-eval --slope-limit-ppm: a device 600 ppm fast lies beyond the mapper's default limit (500 ppm),
# which is counted and warned about; with the limit raised to 1000 ppm it maps as well as a slower one.
# Run with -DEVAL=<ravon-clock-eval> -DWORK=<folder>.
include(${CMAKE_CURRENT_LIST_DIR}/fields.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
clock_eval(ignored --write-csv ${WORK} --skew-ppm 600)
set(fast ${WORK}/constant-skew.csv)

clock_eval(default_limit --csv ${fast})
clock_eval_row("${default_limit}" constant-skew.csv row)
list(GET row ${CSV_BEYOND} beyond)
if(beyond LESS 1 OR NOT default_limit MATCHES "beyond the slope limit of 500 ppm")
  message(FATAL_ERROR "600 ppm against the default limit: expected a count beyond it and a warning:\n${default_limit}")
endif()

clock_eval(raised --csv ${fast} --slope-limit-ppm 1000)
clock_eval_row("${raised}" constant-skew.csv row)
list(GET row ${CSV_BEYOND} beyond)
list(GET row ${CSV_P99} p99)
if(NOT beyond EQUAL 0 OR p99 GREATER 50 OR raised MATCHES "warning")
  message(FATAL_ERROR "600 ppm within a 1000 ppm limit: expected nothing beyond it and p99 <= 50 us:\n${raised}")
endif()
file(REMOVE_RECURSE ${WORK})
