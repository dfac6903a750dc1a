#include "drivers/can/slcan_protocol.hpp"
#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

constexpr EnumNames<CanBackend, 4> kBackends{{{"socketcan", CanBackend::kSocketCan},
                                              {"slcan", CanBackend::kSlcan},
                                              {"mock", CanBackend::kMock},
                                              {"none", CanBackend::kNone}}};

void read_bitrate(YamlSection& section, std::uint32_t& bitrate) {
  std::uint32_t read_value = 0;
  if (!section.optional("bitrate", read_value)) return;
  if (drivers::can::slcan::bitrate_command(read_value)) {
    bitrate = read_value;
  } else {
    section.error("bitrate",
                  "expected a standard CAN bit rate (10000, 20000, 50000, 100000, 125000, 250000, "
                  "500000, 800000 or 1000000), got " +
                      shown(read_value));
  }
}

void read_decoder(YamlSection section, drivers::can::DspDecoderConfig& decoder) {
  read_positive(section, "max_ticks_per_sample", decoder.max_ticks_per_sample);
  read_positive(section, "resync_after_rejections", decoder.resync_after_rejections);
  section.finish();
}

}  // namespace

void read_can(YamlSection section, const std::filesystem::path& base_dir, CanConfig& can) {
  if (read_enum(section, "backend", can.backend, kBackends, true)) {
    switch (can.backend) {
      case CanBackend::kSocketCan:
        if (section.required("interface", can.socketcan.interface) && can.socketcan.interface.empty())
          section.error("interface", "must not be empty");
        if (section.has("bitrate"))
          section.error("bitrate", "SocketCAN takes the bit rate from the interface (ip link set " +
                                       can.socketcan.interface + " type can bitrate N); remove it here");
        break;
      case CanBackend::kSlcan:
        if (section.required("device", can.slcan.device) && can.slcan.device.empty())
          section.error("device", "must not be empty");
        read_bitrate(section, can.slcan.bitrate);
        break;
      case CanBackend::kMock: {
        std::filesystem::path replay;
        if (read_path(section, "replay", base_dir, replay, false)) can.replay = replay;
        read_bitrate(section, can.mock_bitrate);
        break;
      }
      case CanBackend::kNone:
        break;
    }
    if (can.backend != CanBackend::kNone) read_decoder(section.section("decoder"), can.decoder);
  }
  section.finish();
}

void read_wheels(YamlSection section, drivers::can::WheelGeometry& wheels) {
  const bool mode_read = read_enum(section, "mode", wheels.mode, kSteeringModes, true);
  section.required("wheel_radius_m", wheels.wheel_radius_m);
  section.required("ticks_per_revolution", wheels.ticks_per_revolution);
  section.required("wheelbase_m", wheels.wheelbase_m);
  section.required("track_m", wheels.track_m);
  if (mode_read && wheels.mode == drivers::can::SteeringMode::kSkidSteer) {
    wheels.effective_track_m = wheels.track_m;
    section.optional("effective_track_m", wheels.effective_track_m);
  }
  if (auto valid = drivers::can::validate(wheels); !valid) section.error(valid.error().message);
  section.finish();
}

}  // namespace ravon::rig::detail
