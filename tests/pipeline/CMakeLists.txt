ravon_add_test(pipeline_tests SOURCES latency_stats_test.cpp LINKS ravon::pipeline)
ravon_add_test(pipeline_threaded_tests SOURCES bounded_queue_test.cpp stop_signal_test.cpp LINKS ravon::pipeline
  LABELS threaded)
