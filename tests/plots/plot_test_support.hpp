#pragma once
// What the plot tests share: a scratch folder, whether gnuplot is on PATH, a PNG's size, a file's text.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace ravon::plots::testing {

inline constexpr const char* kNoGnuplot =
    "gnuplot is not on PATH (Debian: apt-get install gnuplot-nox): no PNG to check";

// A fresh folder, removed with everything in it when the object goes.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ravon-plots-XXXXXX").string();
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// PATH set to `folder` while the object lives.
class PathOverride {
 public:
  explicit PathOverride(const std::filesystem::path& folder) {
    if (const char* old = std::getenv("PATH")) saved_ = old;
    ::setenv("PATH", folder.c_str(), 1);
  }
  ~PathOverride() {
    if (saved_) {
      ::setenv("PATH", saved_->c_str(), 1);
    } else {
      ::unsetenv("PATH");
    }
  }
  PathOverride(const PathOverride&) = delete;
  PathOverride& operator=(const PathOverride&) = delete;

 private:
  std::optional<std::string> saved_;
};

inline bool gnuplot_on_path() {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(folder.empty() ? "." : folder) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

// {width, height} of a PNG read back, {0, 0} when it cannot be read.
inline cv::Size png_size(const std::filesystem::path& png) {
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  return image.empty() ? cv::Size() : image.size();
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string first_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

inline int occurrences(std::string_view text, std::string_view needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string_view::npos; at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

}  // namespace ravon::plots::testing
