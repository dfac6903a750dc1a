#include "mocks/recording/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>

namespace ravon::mocks::recording {
namespace {

hal::Error os_error(const std::filesystem::path& file, std::string_view action, int error_number) {
  return hal::Error{hal::ErrorCode::kIo, "cannot " + std::string(action) + " " + file.string() + ": " +
                                             std::strerror(error_number)};
}

// Writes everything, retrying on EINTR and short writes; the errno of the failure otherwise.
int write_all(int descriptor, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(descriptor, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (written == 0) return ENOSPC;
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return 0;
}

}  // namespace

AppendFile::AppendFile(std::filesystem::path path, int descriptor, std::int64_t size)
    : path_(std::move(path)), descriptor_(descriptor), size_(size) {}

AppendFile::AppendFile(AppendFile&& other) noexcept
    : path_(std::move(other.path_)), descriptor_(std::exchange(other.descriptor_, -1)), size_(other.size_) {}

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    if (descriptor_ >= 0) ::close(descriptor_);
    path_ = std::move(other.path_);
    descriptor_ = std::exchange(other.descriptor_, -1);
    size_ = other.size_;
  }
  return *this;
}

AppendFile::~AppendFile() {
  if (descriptor_ >= 0) ::close(descriptor_);
}

hal::Result<AppendFile> AppendFile::open(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (descriptor < 0) return tl::unexpected(os_error(file, "open", errno));
  struct stat status {};
  if (::fstat(descriptor, &status) != 0) {
    const int error_number = errno;
    ::close(descriptor);
    return tl::unexpected(os_error(file, "stat", error_number));
  }
  return AppendFile(file, descriptor, static_cast<std::int64_t>(status.st_size));
}

hal::Status AppendFile::append(std::string_view text) {
  if (descriptor_ < 0) return hal::make_error(hal::ErrorCode::kIo, "write to a closed file");
  const int error_number = write_all(descriptor_, text.data(), text.size());
  if (error_number != 0) {
    // Cut a partial row off again; if even that fails the reader reports the broken last line.
    hal::Error error = os_error(path_, "write", error_number);
    if (::ftruncate(descriptor_, static_cast<off_t>(size_)) != 0) {
      error.message += " (and cutting the partial row off failed: " + std::string(std::strerror(errno)) + ")";
    }
    return tl::unexpected(std::move(error));
  }
  size_ += static_cast<std::int64_t>(text.size());
  return {};
}

hal::Status AppendFile::sync() {
  if (descriptor_ >= 0 && ::fsync(descriptor_) != 0) return tl::unexpected(os_error(path_, "fsync", errno));
  return {};
}

hal::Status write_file_atomically(const std::filesystem::path& file, std::span<const std::uint8_t> bytes) {
  std::filesystem::path temporary = file;
  temporary += ".part";
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0) return tl::unexpected(os_error(temporary, "create", errno));
  int error_number = write_all(descriptor, reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (::close(descriptor) != 0 && error_number == 0) error_number = errno;
  if (error_number == 0 && ::rename(temporary.c_str(), file.c_str()) != 0) {
    error_number = errno;
    ::unlink(temporary.c_str());
    return tl::unexpected(os_error(file, "rename into", error_number));
  }
  if (error_number != 0) {
    ::unlink(temporary.c_str());
    return tl::unexpected(os_error(file, "write", error_number));
  }
  return {};
}

hal::Status create_folders(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    return hal::make_error(hal::ErrorCode::kIo,
                           "cannot create folder " + folder.string() + ": " + error.message());
  }
  return {};
}

}  // namespace ravon::mocks::recording
