# ravon::plots: plots drawn by gnuplot. A plot is a CSV and a gnuplot script written beside its PNG, so a user
# can restyle the script and draw it again; this library writes the files and runs gnuplot on the script.
add_library(ravon_plots STATIC src/gnuplot.cpp src/script.cpp src/text_file.cpp)
add_library(ravon::plots ALIAS ravon_plots)
target_include_directories(ravon_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ravon_plots PUBLIC ravon::hal PRIVATE spdlog::spdlog)
ravon_target_defaults(ravon_plots)
