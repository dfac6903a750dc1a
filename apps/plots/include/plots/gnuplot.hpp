#pragma once
// Runs gnuplot on a plot's script. Without gnuplot a program still writes every plot's CSV and script and
// says once that it drew no PNG.
#include <filesystem>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::plots {

// Writes `script` to `script_file` and runs `gnuplot` (looked up on PATH) on it in the script's folder, so
// a script names its CSV and PNG relative to itself and `gnuplot NAME.gp` there draws it again. Without
// gnuplot on PATH: warns once per process and succeeds. gnuplot failing on the script is an error naming
// the script, with what gnuplot printed.
hal::Status render(const std::filesystem::path& script_file, std::string_view script);

// Whether a render in this process found no gnuplot (and so drew no PNG).
bool gnuplot_missing();

}  // namespace ravon::plots
