#pragma once
// Whole-file reads and writes with errors that name the file.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::drivers::dds::keystore {

inline constexpr mode_t kPublicMode = 0644;
inline constexpr mode_t kPrivateMode = 0600;

// "<path>: missing" where it does not exist.
hal::Result<std::string> read_file(const std::filesystem::path& path);
// Creates or replaces `path` with exactly `mode` (whatever the umask), so a key is never readable by
// others, not even while it is written.
hal::Status write_file(const std::filesystem::path& path, std::string_view bytes, mode_t mode = kPublicMode);
hal::Status copy_bytes(const std::filesystem::path& from, const std::filesystem::path& to);
hal::Status make_directories(const std::filesystem::path& path);

// Every keystore error: "<path>: <what>", hal::ErrorCode::kConfig.
tl::unexpected<hal::Error> file_error(const std::filesystem::path& path, std::string_view what);

}  // namespace ravon::drivers::dds::keystore
