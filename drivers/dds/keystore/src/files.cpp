#include "files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ravon::drivers::dds::keystore {

namespace {

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  // close(2)'s own error counts: it may report a failed write-back.
  int release_and_close() { return ::close(std::exchange(fd_, -1)); }

 private:
  int fd_;
};

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

tl::unexpected<hal::Error> file_error(const std::filesystem::path& path, std::string_view what) {
  return hal::make_error(hal::ErrorCode::kConfig, path.string() + ": " + std::string(what));
}

hal::Result<std::string> read_file(const std::filesystem::path& path) {
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0)
    return file_error(path, errno == ENOENT ? std::string("missing") : "cannot open: " + errno_text());
  std::string bytes;
  char buffer[16384];
  while (true) {
    const ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return file_error(path, "cannot read: " + errno_text());
    if (got == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(got));
  }
  return bytes;
}

hal::Status write_file(const std::filesystem::path& path, std::string_view bytes, mode_t mode) {
  FileDescriptor fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode & 0600));
  if (fd.get() < 0) return file_error(path, "cannot create: " + errno_text());
  if (::fchmod(fd.get(), mode) != 0) return file_error(path, "cannot set its mode: " + errno_text());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote < 0) return file_error(path, "cannot write: " + errno_text());
    done += static_cast<std::size_t>(wrote);
  }
  if (fd.release_and_close() != 0) return file_error(path, "cannot write: " + errno_text());
  return {};
}

hal::Status copy_bytes(const std::filesystem::path& from, const std::filesystem::path& to) {
  auto bytes = read_file(from);
  if (!bytes) return tl::unexpected(bytes.error());
  return write_file(to, *bytes);
}

hal::Status make_directories(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) return file_error(path, "cannot create the folder: " + error.message());
  return {};
}

}  // namespace ravon::drivers::dds::keystore
