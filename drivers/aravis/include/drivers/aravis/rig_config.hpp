#pragma once
// What the rig configuration asks of a GigE or USB3 Vision stereo pair. Plain values: the rig loader fills
// them from YAML, tests fill them in code. An absent optional leaves the camera's own setting alone.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace ravon::aravis {

enum class Side { kLeft, kRight };
const char* to_string(Side side);

struct Roi {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct CameraConfig {
  // Serial number, Aravis device id ("Aravis-Fake-GV01"), user-defined name or IP address.
  std::string id;
  std::string pixel_format = "Mono8";  // a GenICam PixelFormat entry the hal can carry
  std::optional<Roi> roi;
  bool auto_exposure = false;
  std::optional<double> exposure_us;  // fixed exposure, used when auto_exposure is false
  bool auto_gain = false;
  std::optional<double> gain;  // fixed gain (camera units, usually dB), used when auto_gain is false
  // Free-running rate. Ignored by the camera while a trigger source is set.
  std::optional<double> frame_rate_hz;
  // "Line1", "Software", ...: hardware-triggered cameras of a pair share one trigger line.
  std::optional<std::string> trigger_source;
  // GigE Vision only (USB3 Vision has no packets): bytes per stream packet, or negotiated when absent.
  std::optional<std::uint32_t> packet_size;
  std::optional<std::int64_t> inter_packet_delay_ns;  // GevSCPD, the gap between stream packets
};

struct TransportConfig {
  int buffers_per_camera = 8;
  // Loopback needs both: the packet socket does not see loopback traffic, and a fixed small socket
  // buffer overflows at a full frame burst. See loopback().
  bool packet_socket_disabled = false;
  bool socket_buffer_auto = false;
  // A camera that sends no complete frame for this long counts as lost, like a lost control channel.
  std::chrono::milliseconds frame_timeout{1000};
  std::chrono::milliseconds reconnect_backoff_min{100};
  std::chrono::milliseconds reconnect_backoff_max{2000};

  // Settings for fake cameras on 127.0.0.x (the bench and the tests).
  static TransportConfig loopback() {
    TransportConfig config;
    config.packet_socket_disabled = true;
    config.socket_buffer_auto = true;
    return config;
  }
};

enum class PairingClock {
  kDevice,       // camera time stamps: triggered pairs, or free-running cameras on a shared (PTP) clock
  kHostArrival,  // host arrival: free-running cameras whose clocks are not synchronised
};

struct PairingConfig {
  PairingClock clock = PairingClock::kDevice;
  std::chrono::nanoseconds tolerance = std::chrono::milliseconds(2);
  // Frames that wait for a partner, per side; the oldest beyond this is dropped as unmatched.
  int max_pending = 3;
  int output_queue = 2;  // pairs waiting for receive(); the oldest is dropped when it overflows
};

struct StereoRigConfig {
  CameraConfig left;
  CameraConfig right;
  TransportConfig transport;
  PairingConfig pairing;
};

}  // namespace ravon::aravis
