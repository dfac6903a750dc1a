#pragma once
// The capture side of ravon-record: one thread receives stereo pairs, another CAN frames, and both offer
// what they get to the Recorder until the source ends, a limit is reached, `stop` is set (Ctrl-C) or the
// recording fails (a full disk).
#include <atomic>
#include <cstdint>
#include <functional>

#include "record/recorder.hpp"
#include "record/sources.hpp"

namespace ravon::record {

struct CaptureLimits {
  double duration_s = 0;      // 0: no limit
  std::size_t max_pairs = 0;  // pairs received; 0: no limit
};

struct CaptureSummary {
  std::uint64_t pairs_received = 0;
  std::uint64_t camera_errors = 0;  // failed receives other than timeouts (lost frames, reconnects)
  std::uint64_t can_errors = 0;
  bool source_ended = false;
};

// Called for every pair received, before it is offered (the live tap of a test or a preview).
using PairTap = std::function<void(const hal::StereoFrame&)>;

hal::Result<CaptureSummary> run_capture(RecordSources& sources, Recorder& recorder,
                                        const std::atomic<bool>& stop, const CaptureLimits& limits,
                                        const PairTap& tap = {});

}  // namespace ravon::record
