#pragma once
// Reads chronyd's tracking state through `chronyc -c tracking` and turns it into a health value that the
// pipeline reports and that can downgrade fusion when the computer is not synchronised within a bound.
// With no chronyd, or chronyd not synchronised, the health says so; nothing throws.
#include <cstdint>
#include <optional>
#include <string>

#include "timesync/chrony_tracking.hpp"

namespace ravon::timesync {

struct ChronyMonitorConfig {
  std::string chronyc = "chronyc";  // looked up on PATH unless it holds a '/'
  std::string host = "127.0.0.1";   // chronyd's command address
  int port = 323;                   // chronyd's cmdport
  std::int64_t command_timeout_ns = 2'000'000'000;
  // Synchronised within the bound: |offset| + root delay / 2 + root dispersion (chrony's maximum error)
  double max_error_s = 0.010;
  // The last clock update may be at most this old (seconds); older means the sources were lost.
  double max_update_age_s = 60;
};

enum class SyncState {
  kSynchronised,     // within the bound, updated recently: fusion may rely on cross-computer stamps
  kOutOfBound,       // synchronised, but the error bound exceeds max_error_s
  kStale,            // no clock update for longer than max_update_age_s
  kNotSynchronised,  // chronyd runs but has no reference (yet)
  kNoDaemon,         // chronyd does not answer
  kError,            // chronyc missing, timed out, or printed something that does not parse
};

const char* to_string(SyncState state);

struct SyncHealth {
  SyncState state = SyncState::kError;
  std::string message;
  std::optional<ChronyTracking> tracking;
  double error_bound_s = 0;  // chrony's maximum error, when tracking is known
  double update_age_s = 0;   // seconds since the last clock update, when tracking is known

  bool fusion_allowed() const { return state == SyncState::kSynchronised; }
};

// Judges a tracking state at system time now_s (seconds since the epoch).
SyncHealth assess(const ChronyTracking& tracking, double now_s, const ChronyMonitorConfig& config);

class ChronyMonitor {
 public:
  explicit ChronyMonitor(ChronyMonitorConfig config) : config_(std::move(config)) {}
  // Runs chronyc once (bounded by command_timeout_ns) and assesses the answer. Blocks: call it from a
  // monitoring thread, not a sensor thread.
  SyncHealth check() const;

 private:
  ChronyMonitorConfig config_;
};

}  // namespace ravon::timesync
