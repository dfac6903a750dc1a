#pragma once
// Files a recording writes, with every operating-system error reported as kIo naming the file and the
// reason ("No space left on device"). Rows are appended with write(2) as soon as they are given, so a
// process that dies leaves every complete row readable; a row that does not fit is cut off again, so
// the file never ends in half a row.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::mocks::recording {

class AppendFile {
 public:
  // Creates the file (or appends to an existing one).
  static hal::Result<AppendFile> open(const std::filesystem::path& file);

  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();

  // Writes all of `text` or nothing.
  hal::Status append(std::string_view text);
  // Asks the kernel to put what was written on the disk (fsync).
  hal::Status sync();
  const std::filesystem::path& path() const { return path_; }

 private:
  AppendFile(std::filesystem::path path, int descriptor, std::int64_t size);

  std::filesystem::path path_;
  int descriptor_ = -1;
  std::int64_t size_ = 0;
};

// Writes `bytes` to `file` through a temporary name and a rename, so `file` is either absent or whole.
hal::Status write_file_atomically(const std::filesystem::path& file, std::span<const std::uint8_t> bytes);

// mkdir -p, as kIo with the reason.
hal::Status create_folders(const std::filesystem::path& folder);

}  // namespace ravon::mocks::recording
