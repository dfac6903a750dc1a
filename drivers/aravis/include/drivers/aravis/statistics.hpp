#pragma once
#include <cstdint>

namespace ravon::aravis {

enum class ConnectionState {
  kDisconnected,  // not started, or stopped
  kStreaming,
  kLost,  // control lost or no frames for the frame timeout; reconnecting with backoff
};
const char* to_string(ConnectionState state);

// Counts for one camera since the driver opened it, summed over reconnections.
struct CameraStreamStatistics {
  // From Aravis's stream.
  std::uint64_t completed = 0;  // complete buffers
  std::uint64_t failed = 0;     // buffers that ended in any error
  std::uint64_t underruns = 0;  // frames that found no free buffer
  std::uint64_t resent_packets = 0;
  std::uint64_t missing_packets = 0;
  // Seen by the driver when it popped the buffer; each of these is dropped, never delivered.
  std::uint64_t incomplete = 0;  // missing packets, wrong packet id or size mismatch
  std::uint64_t timed_out = 0;
  std::uint64_t other_failures = 0;
  std::uint64_t frames = 0;  // complete frames handed to the pairing
  // Connection.
  std::uint64_t losses = 0;      // times the camera vanished
  std::uint64_t reconnects = 0;  // times it came back and resumed streaming
};

struct PairingStatistics {
  std::uint64_t pairs = 0;  // pairs made; overflow_pairs of them were dropped before receive() took them
  std::uint64_t unmatched_left = 0;
  std::uint64_t unmatched_right = 0;
  std::uint64_t overflow_pairs = 0;  // pairs dropped because nobody called receive() in time
  std::uint64_t backlog_drops = 0;   // frames dropped because the pairing thread fell behind
};

struct RigStatistics {
  CameraStreamStatistics left;
  CameraStreamStatistics right;
  PairingStatistics pairing;
};

}  // namespace ravon::aravis
