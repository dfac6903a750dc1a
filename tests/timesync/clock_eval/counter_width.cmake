# ravon-clock-eval --csv with --ticks-per-second and --counter-bits: a 32-bit us counter that wraps is
# unwrapped as for a live device, not taken for a reset; without the declared width it is one.
# Run with -DEVAL=<ravon-clock-eval> -DWORK=<folder>.
include(${CMAKE_CURRENT_LIST_DIR}/fields.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
clock_eval(ignored --write-csv ${WORK})
set(wrap ${WORK}/wrap-32bit-us.csv)  # raw 32-bit us ticks, wrapping 25 s in

clock_eval(declared --csv ${wrap} --ticks-per-second 1000000 --counter-bits 32)
clock_eval_row("${declared}" wrap-32bit-us.csv row)
list(GET row ${CSV_RESETS} resets)
list(GET row ${CSV_P99} p99)
if(NOT resets EQUAL 0 OR p99 GREATER 50)
  message(FATAL_ERROR "the declared 32-bit counter's wrap: expected no reset and p99 <= 50 us:\n${declared}")
endif()

clock_eval(undeclared --csv ${wrap} --ticks-per-second 1000000)
clock_eval_row("${undeclared}" wrap-32bit-us.csv row)
list(GET row ${CSV_RESETS} resets)
if(resets LESS 1)
  message(FATAL_ERROR "without --counter-bits 32 the wrap must read as a reset:\n${undeclared}")
endif()
file(REMOVE_RECURSE ${WORK})
