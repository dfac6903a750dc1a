#pragma once
// Reading dataset images (8-bit or 16-bit grey PNGs) into hal::Image, and listing image folders.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "hal/image.hpp"
#include "hal/result.hpp"

namespace ravon::mocks::dataset {

// Reads one grey image file. A missing or unreadable file gives kIo with the OS reason; a file that
// does not decode, is not single-channel 8/16 bit, or differs from the expected size (when given,
// non-zero) gives kInvalidData. Every message names the file. Keeps its file buffer between reads; each
// image gets its own pixel buffer, freed with its last hal::Image copy.
class ImageFileReader {
 public:
  hal::Result<hal::Image> read(const std::filesystem::path& file, int expected_width = 0,
                               int expected_height = 0);

 private:
  std::vector<std::uint8_t> bytes_;
};

// The regular files in `folder` with extension `extension` (".png"), sorted by name; kIo when the
// folder cannot be listed.
hal::Result<std::vector<std::filesystem::path>> list_files(const std::filesystem::path& folder,
                                                           std::string_view extension);

}  // namespace ravon::mocks::dataset
