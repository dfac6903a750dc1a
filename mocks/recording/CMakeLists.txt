ravon_add_library(NAME mocks_recording FOLDER ${PROJECT_SOURCE_DIR}/mocks
  SOURCES
    output_files.cpp
    recording_csv.cpp
    recording_writer.cpp
    recording_reader.cpp)
target_link_libraries(ravon_mocks_recording
  PUBLIC ravon::hal ravon::mocks_dataset
  PRIVATE opencv_core opencv_imgcodecs)
