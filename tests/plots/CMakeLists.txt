# The plots drawn by gnuplot: the runner (ravon::plots), ravon-eval's plots and the sweep's, each from a known
# CSV or trajectory to a PNG of its script's size (skipped without gnuplot on PATH), and without gnuplot the
# CSVs and scripts with one notice. ravon-eval --plot runs as a program, once with a PATH that lacks gnuplot.
ravon_add_test(plots_tests SOURCES gnuplot_test.cpp eval_plots_test.cpp sweep_plot_test.cpp
  ravon_eval_plot_test.cpp LINKS ravon::plots ravon_eval_plots ravon_sweep_core opencv_imgcodecs spdlog::spdlog)
add_dependencies(plots_tests ravon-eval)
target_compile_definitions(plots_tests PRIVATE RAVON_EVAL_BINARY="$<TARGET_FILE:ravon-eval>")
