#pragma once
// A whole text file (a plot's CSV or script) written at once; the error names the file.
#include <filesystem>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::plots {

hal::Status write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace ravon::plots
