#pragma once
// A fresh folder per test, and whole-file helpers for the keystore tests.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support/temp_folder.hpp"

namespace ravon::keystore_testing {

using test_support::TempFolder;

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Replaces the first `from` in the file; false where there is none.
inline bool replace_in_file(const std::filesystem::path& path, const std::string& from,
                            const std::string& to) {
  std::string text = read_text(path);
  const auto at = text.find(from);
  if (at == std::string::npos) return false;
  text.replace(at, from.size(), to);
  write_text(path, text);
  return true;
}

}  // namespace ravon::keystore_testing
