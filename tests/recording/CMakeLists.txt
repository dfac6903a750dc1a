ravon_add_test(recording_tests
  SOURCES recording_round_trip_test.cpp recording_corrupt_rows_test.cpp recording_full_disk_test.cpp parser_mutation_test.cpp
  LINKS ravon::mocks_recording ravon::mocks_dataset opencv_core opencv_imgcodecs)
