#include "mocks/dataset/image_files.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <system_error>

#include "read_whole_file.hpp"

namespace ravon::mocks::dataset {

hal::Result<hal::Image> ImageFileReader::read(const std::filesystem::path& file, int expected_width,
                                              int expected_height) {
  if (auto status = read_whole_file(file, bytes_, "image"); !status) return tl::unexpected(status.error());
  // A new pixel buffer per image: imdecode into a reused buffer returns that buffer untouched, and so
  // indistinguishable from success, when the header does not decode. (PNG decoding allocates per image
  // anyway.)
  auto decoded = std::make_shared<cv::Mat>();
  try {
    *decoded = cv::imdecode(bytes_, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& error) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           file.string() + ": cannot decode image: " + error.what());
  }
  if (decoded->empty()) {
    return hal::make_error(hal::ErrorCode::kInvalidData, file.string() + ": not a decodable image (" +
                                                             std::to_string(bytes_.size()) + " bytes)");
  }
  hal::PixelFormat format = hal::PixelFormat::kMono8;
  if (decoded->type() == CV_16UC1) {
    format = hal::PixelFormat::kMono16;
  } else if (decoded->type() != CV_8UC1) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           file.string() + ": expected a single-channel 8- or 16-bit grey image, got " +
                               std::to_string(decoded->channels()) + " channel(s) of depth " +
                               std::to_string(decoded->elemSize1() * 8) + " bit");
  }
  if ((expected_width > 0 && decoded->cols != expected_width) ||
      (expected_height > 0 && decoded->rows != expected_height)) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           file.string() + ": image is " + std::to_string(decoded->cols) + "x" +
                               std::to_string(decoded->rows) + ", the calibration says " +
                               std::to_string(expected_width) + "x" + std::to_string(expected_height));
  }
  const std::uint8_t* pixels = decoded->ptr<std::uint8_t>();
  const int width = decoded->cols;
  const int height = decoded->rows;
  const std::size_t stride = decoded->step[0];
  return hal::Image::wrap(pixels, width, height, stride, format, std::move(decoded));
}

hal::Result<std::vector<std::filesystem::path>> list_files(const std::filesystem::path& folder,
                                                           std::string_view extension) {
  std::error_code error;
  std::filesystem::directory_iterator entries(folder, error);
  if (error) {
    return hal::make_error(hal::ErrorCode::kIo, "cannot list " + folder.string() + ": " + error.message());
  }
  std::vector<std::filesystem::path> files;
  for (; entries != std::filesystem::directory_iterator(); entries.increment(error)) {
    if (error) break;
    if (entries->path().extension() == extension && entries->is_regular_file(error)) {
      files.push_back(entries->path());
    }
  }
  if (error) {
    return hal::make_error(hal::ErrorCode::kIo, "cannot list " + folder.string() + ": " + error.message());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ravon::mocks::dataset
