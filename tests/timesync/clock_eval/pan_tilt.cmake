# ravon-clock-eval's synthetic mode scores a stream of the pan/tilt unit's kind (100 Hz, a free-running
# 32-bit us counter with its own skew) beside the camera's and the DSP's, within the constant-skew bar.
# Run with -DEVAL=<ravon-clock-eval>.
include(${CMAKE_CURRENT_LIST_DIR}/fields.cmake)
clock_eval(table --seeds 3)
clock_eval_row("${table}" pan-tilt-100hz-us32 row)
# pool99 p50 p99 p99w max over naive_p99 bound% outl resets unmapped beyond
list(GET row 0 pool99)
list(GET row 9 resets)
list(GET row 10 unmapped)
list(GET row 11 beyond)
if(pool99 GREATER 50 OR NOT resets EQUAL 0 OR NOT unmapped EQUAL 0 OR NOT beyond EQUAL 0 OR row MATCHES "bar missed")
  message(FATAL_ERROR "the pan/tilt stream missed the bar (pool99 <= 50 us, no reset, none unmapped):\n${table}")
endif()
