#pragma once
// Reads a recorded or externally generated clock stream: one `device_ns,host_ns,true_ns` line per sample.
// Blank lines and lines starting with '#' are skipped; anything else that does not parse is an error that
// names the file and line.
#include <string>

#include "clock_stream.hpp"
#include "hal/result.hpp"

namespace ravon::clock_eval {

hal::Result<ClockStream> read_csv_stream(const std::string& path);
hal::Status write_csv_stream(const ClockStream& stream, const std::string& path);

}  // namespace ravon::clock_eval
