#include "hal/image.hpp"
#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

constexpr EnumNames<aravis::PairingClock, 2> kPairingClocks{
    {{"device", aravis::PairingClock::kDevice}, {"host_arrival", aravis::PairingClock::kHostArrival}}};

constexpr std::array kPixelFormats{hal::PixelFormat::kMono8,    hal::PixelFormat::kMono16,
                                   hal::PixelFormat::kBayerRG8, hal::PixelFormat::kBayerGR8,
                                   hal::PixelFormat::kBayerGB8, hal::PixelFormat::kBayerBG8};

void read_pixel_format(YamlSection& section, std::string& pixel_format) {
  std::string name;
  if (!section.optional("pixel_format", name)) return;
  std::string allowed;
  for (const auto format : kPixelFormats) {
    if (name == hal::to_string(format)) {
      pixel_format = name;
      return;
    }
    allowed += (allowed.empty() ? "" : ", ") + std::string(hal::to_string(format));
  }
  section.error("pixel_format", "expected one of " + allowed + ", got '" + name + "'");
}

void read_roi(YamlSection& section, std::optional<aravis::Roi>& roi) {
  std::vector<int> values;
  if (!section.optional("roi", values)) return;
  if (values.size() != 4 || values[0] < 0 || values[1] < 0 || values[2] <= 0 || values[3] <= 0) {
    section.error("roi", "expected [x, y, width, height] with x, y >= 0 and width, height > 0");
    return;
  }
  roi = aravis::Roi{values[0], values[1], values[2], values[3]};
}

template <typename T>
void read_optional_value(YamlSection& section, const std::string& key, std::optional<T>& value) {
  T read_value{};
  if (section.optional(key, read_value)) value = read_value;
}

void read_camera(YamlSection section, aravis::CameraConfig& camera) {
  if (section.required("id", camera.id) && camera.id.empty()) section.error("id", "must not be empty");
  read_pixel_format(section, camera.pixel_format);
  read_roi(section, camera.roi);
  section.optional("auto_exposure", camera.auto_exposure);
  double exposure_us = 0;
  read_positive(section, "exposure_us", exposure_us);
  if (exposure_us > 0) camera.exposure_us = exposure_us;
  section.optional("auto_gain", camera.auto_gain);
  read_optional_value(section, "gain", camera.gain);
  double rate_hz = 0;
  read_positive(section, "rate_hz", rate_hz);
  if (rate_hz > 0) camera.frame_rate_hz = rate_hz;
  std::string trigger;
  if (section.optional("trigger", trigger)) {
    if (trigger.empty()) {
      section.error("trigger", "must not be empty");
    } else {
      camera.trigger_source = trigger;
    }
  }
  if (camera.frame_rate_hz && camera.trigger_source)
    section.error("trigger", "give either rate_hz (free-running) or trigger, not both");
  std::uint32_t packet_size = 0;
  read_at_least(section, "packet_size", packet_size, std::uint32_t{576});
  if (packet_size > 0) camera.packet_size = packet_size;
  std::int64_t inter_packet_delay_ns = -1;
  read_at_least(section, "inter_packet_delay_ns", inter_packet_delay_ns, std::int64_t{0});
  if (inter_packet_delay_ns >= 0) camera.inter_packet_delay_ns = inter_packet_delay_ns;
  section.finish();
}

void read_transport(YamlSection section, aravis::TransportConfig& transport) {
  bool loopback = false;
  if (section.optional("loopback", loopback) && loopback) transport = aravis::TransportConfig::loopback();
  read_positive(section, "buffers_per_camera", transport.buffers_per_camera);
  section.optional("packet_socket_disabled", transport.packet_socket_disabled);
  section.optional("socket_buffer_auto", transport.socket_buffer_auto);
  read_ms(section, "frame_timeout_ms", transport.frame_timeout);
  read_ms(section, "reconnect_backoff_min_ms", transport.reconnect_backoff_min);
  read_ms(section, "reconnect_backoff_max_ms", transport.reconnect_backoff_max);
  if (transport.reconnect_backoff_max < transport.reconnect_backoff_min)
    section.error("reconnect_backoff_max_ms", "must not be below reconnect_backoff_min_ms");
  section.finish();
}

void read_pairing(YamlSection section, aravis::PairingConfig& pairing) {
  read_enum(section, "clock", pairing.clock, kPairingClocks, false);
  read_ms(section, "tolerance_ms", pairing.tolerance);
  read_positive(section, "max_pending", pairing.max_pending);
  read_positive(section, "output_queue", pairing.output_queue);
  section.finish();
}

}  // namespace

void read_cameras(YamlSection section, aravis::StereoRigConfig& cameras) {
  read_camera(section.section("left", true), cameras.left);
  read_camera(section.section("right", true), cameras.right);
  if (!cameras.left.id.empty() && cameras.left.id == cameras.right.id)
    section.error("right", "right.id names the same camera as left.id ('" + cameras.left.id + "')");
  read_transport(section.section("transport"), cameras.transport);
  read_pairing(section.section("pairing"), cameras.pairing);
  section.finish();
}

}  // namespace ravon::rig::detail
