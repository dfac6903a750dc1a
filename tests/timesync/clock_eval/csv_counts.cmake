# ravon-clock-eval --csv prints the counts the synthetic mode prints: unmapped samples, outliers, resets,
# samples beyond the slope limit, and the recovery from each reset the mapper detected (samples until the
# error stays under 1 ms and under 100 us). Run with -DEVAL=<ravon-clock-eval> -DWORK=<folder>.
include(${CMAKE_CURRENT_LIST_DIR}/fields.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
clock_eval(ignored --write-csv ${WORK})
clock_eval(table --csv ${WORK}/device-reset.csv --csv ${WORK}/outliers-1pct-50ms.csv)

clock_eval_row("${table}" device-reset.csv reset)
list(GET reset ${CSV_UNMAPPED} unmapped)
list(GET reset ${CSV_RESETS} resets)
list(GET reset ${CSV_BEYOND} beyond)
if(NOT unmapped EQUAL 0 OR NOT resets EQUAL 1 OR NOT beyond EQUAL 0)
  message(FATAL_ERROR "device-reset.csv: expected 0 unmapped, 1 reset, 0 beyond the limit:\n${table}")
endif()
if(NOT table MATCHES "device-reset\\.csv[^\n]*\n +recovery from 1 reset\\(s\\): to 1 ms in <= ([0-9]+) samples, to 100 us in <= ([0-9]+) samples \\(([0-9.]+) s\\)[^\n]*; 0 never")
  message(FATAL_ERROR "no recovery line under device-reset.csv:\n${table}")
endif()
set(to_1ms ${CMAKE_MATCH_1})
set(to_100us ${CMAKE_MATCH_2})
# The bar of the timesync issue: within 1 ms in 10 samples; 100 us comes later (or at the same sample).
if(to_1ms LESS 1 OR to_1ms GREATER 10 OR to_100us LESS to_1ms OR to_100us GREATER 90)
  message(FATAL_ERROR "device-reset.csv recovered in ${to_1ms} samples to 1 ms, ${to_100us} to 100 us:\n${table}")
endif()

clock_eval_row("${table}" outliers-1pct-50ms.csv delayed)
list(GET delayed ${CSV_OUTLIERS} outliers)
list(GET delayed ${CSV_RESETS} resets)
# 1 % of 1800 samples arrive 50 ms late.
if(outliers LESS 10 OR NOT resets EQUAL 0)
  message(FATAL_ERROR "outliers-1pct-50ms.csv: expected >= 10 outliers and no reset:\n${table}")
endif()
if(table MATCHES "outliers-1pct-50ms\\.csv[^\n]*\n +recovery")
  message(FATAL_ERROR "a recovery line for a stream without a reset:\n${table}")
endif()
file(REMOVE_RECURSE ${WORK})
