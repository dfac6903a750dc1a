#pragma once
// Test helpers: a temporary folder removed at the end of the test, and small files and images in it.
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <string_view>

#include "test_support/temp_folder.hpp"

namespace ravon::mocks::testing {

using test_support::TempFolder;

inline void write_file(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A grey image whose pixels depend on `seed`, so different frames differ.
inline cv::Mat test_image(int width, int height, int seed) {
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(x * 3 + y * 7 + seed * 11);
  }
  return image;
}

inline void write_png(const std::filesystem::path& file, const cv::Mat& image) {
  std::filesystem::create_directories(file.parent_path());
  cv::imwrite(file.string(), image);
}

}  // namespace ravon::mocks::testing
