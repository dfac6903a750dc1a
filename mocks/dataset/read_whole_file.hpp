#pragma once
// Reads a whole file into `out` (std::string or std::vector<std::uint8_t>), reusing its storage; `what`
// names the kind of file in the error ("image"), or is empty.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "hal/result.hpp"

namespace ravon::mocks::dataset {

template <typename Buffer>
hal::Status read_whole_file(const std::filesystem::path& path, Buffer& out, const std::string& what) {
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  const std::string name = what.empty() ? path.string() : what + " " + path.string();
  errno = 0;
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) return hal::make_error(hal::ErrorCode::kIo, "cannot open " + name + ": " + std::strerror(errno));
  out.clear();
  typename Buffer::value_type chunk[1 << 16];
  while (true) {
    const std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get());
    out.insert(out.end(), chunk, chunk + got);
    if (got < sizeof chunk) break;
  }
  if (std::ferror(file.get()))
    return hal::make_error(hal::ErrorCode::kIo, "cannot read " + name + ": " + std::strerror(errno));
  return {};
}

}  // namespace ravon::mocks::dataset
