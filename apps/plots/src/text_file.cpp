#include "plots/text_file.hpp"

#include <fstream>

namespace ravon::plots {

hal::Status write_text_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return hal::make_error(hal::ErrorCode::kIo, "cannot open " + file.string() + " for writing");
  out << text;
  if (!out.flush()) return hal::make_error(hal::ErrorCode::kIo, "writing " + file.string() + " failed");
  return {};
}

}  // namespace ravon::plots
