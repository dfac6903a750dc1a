#pragma once
// Reads a recorded or externally generated clock stream: one `device,host_ns,true_ns` line per sample, the
// device stamp being the raw counter in the declared clock's ticks (64-bit ns unless declared otherwise), so
// that a wrapping counter is unwrapped by the mapper as for a live device. An optional first line names the
// columns: `device_ns,host_ns,true_ns` or `device_ticks,host_ns,true_ns`. Blank lines and lines starting
// with '#' are skipped; anything else that does not parse is an error that names the file and line.
#include <cstdint>
#include <string>

#include "clock_stream.hpp"
#include "hal/result.hpp"

namespace ravon::clock_eval {

struct CsvClock {
  std::uint64_t ticks_per_second = 1'000'000'000;
  std::uint8_t counter_bits = 64;
};

hal::Result<ClockStream> read_csv_stream(const std::string& path, const CsvClock& clock = {});
// Writes the header and, for a clock other than 64-bit ns, a comment naming the options that declare it.
hal::Status write_csv_stream(const ClockStream& stream, const std::string& path);

}  // namespace ravon::clock_eval
