#pragma once
// The one text-reading helper every dataset and recording reader uses: files into memory, numbered
// lines, CSV / whitespace fields, and numbers that either parse completely and finitely or give an
// error naming the file, the line and what is wrong. Pure functions over strings where possible,
// so that fuzz targets can drive them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hal/result.hpp"

namespace ravon::mocks::dataset {

// Where a value came from, for messages such as "calib.txt:3: P1: 'abc' is not a number".
struct TextLocation {
  std::string_view file;
  std::size_t line = 0;  // 1-based; 0 when the error concerns the whole file
};

// An kInvalidData error "file:line: what" (or "file: what" when line is 0).
hal::Error text_error(const TextLocation& where, std::string_view what);

// The whole file, or kIo naming the file and the operating system's reason.
hal::Result<std::string> read_text_file(const std::filesystem::path& path);

struct NumberedLine {
  std::size_t number = 0;  // 1-based line number in the file
  std::string_view text;   // without the line break and without surrounding white space
};

enum class CommentLines { kKeep, kSkipHash };

// The non-blank lines of `text` (LF or CRLF endings), optionally without lines starting with '#'.
std::vector<NumberedLine> content_lines(std::string_view text, CommentLines comments);

// Comma-separated fields, each trimmed of surrounding white space. An empty line gives one empty field.
std::vector<std::string_view> split_csv(std::string_view line);
// Fields separated by runs of spaces or tabs.
std::vector<std::string_view> split_whitespace(std::string_view line);

// Each parser demands the whole field to be the number; `what` names the value in the message.
hal::Result<double> parse_finite_double(std::string_view field, const TextLocation& where,
                                        std::string_view what);
hal::Result<std::int64_t> parse_int64(std::string_view field, const TextLocation& where,
                                      std::string_view what);
hal::Result<std::uint64_t> parse_uint64(std::string_view field, const TextLocation& where,
                                        std::string_view what);
// Hexadecimal without prefix or with "0x".
hal::Result<std::uint64_t> parse_hex_uint64(std::string_view field, const TextLocation& where,
                                            std::string_view what);
// Seconds as written in KITTI times.txt or TUM files ("12.5", "1.000000e-01") into integer nanoseconds.
// A plain decimal is converted exactly; a number with an exponent goes through double and is rounded.
hal::Result<std::int64_t> parse_seconds_as_ns(std::string_view field, const TextLocation& where,
                                              std::string_view what);

// Refuses YAML text that a recursive parser could choke on before it is parsed: more than 1 MiB,
// '['/'{' nested deeper than 32, or lines indented by more than 128 columns. Calibration files are far
// smaller and flatter; this only turns absurd (fuzzed, corrupted) input into a clear error.
hal::Status check_yaml_shape(std::string_view text, std::string_view file_name);

// A quoted field for messages, shortened when long.
std::string quote_field(std::string_view field);

}  // namespace ravon::mocks::dataset
