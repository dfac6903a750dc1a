#include "ptu_bus.hpp"

#include "drivers/can/ptu_protocol.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "rig/rig_config.hpp"

namespace ravon::apps::ptu {
namespace {

OpenedBus slcan(drivers::can::SlcanConfig config) {
  std::string name = config.device;
  return {std::make_unique<drivers::can::SlcanBus>(std::move(config)), std::move(name)};
}

OpenedBus socketcan(drivers::can::SocketCanConfig config) {
  // The unit's two sample identifiers (0x190, 0x191); its commands go out whatever the filter.
  config.filters = {{.id = drivers::can::ptu::kJointAnglesId, .mask = 0x7FE, .extended = false}};
  std::string name = config.interface;
  return {std::make_unique<drivers::can::SocketCanBus>(std::move(config)), std::move(name)};
}

hal::Result<OpenedBus> from_rig(const std::string& file) {
  auto rig = rig::load_rig(file);
  if (!rig) return tl::unexpected(rig.error());
  switch (rig->can.backend) {
    case rig::CanBackend::kSlcan:
      return slcan(rig->can.slcan);
    case rig::CanBackend::kSocketCan:
      return socketcan(rig->can.socketcan);
    case rig::CanBackend::kMock:
    case rig::CanBackend::kNone:
      break;
  }
  return hal::make_error(hal::ErrorCode::kConfig,
                         file + ": can.backend " + rig::to_string(rig->can.backend) +
                             " has no pan/tilt unit to talk to (use slcan or socketcan)");
}

}  // namespace

hal::Result<OpenedBus> open_bus(const BusOptions& options) {
  const int named = !options.rig.empty() + !options.device.empty() + !options.interface.empty();
  if (named != 1) {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        "name one bus: --rig RIG.yaml, --device TTY (SLCAN) or --interface IF (SocketCAN)");
  }
  if (!options.rig.empty()) {
    if (!options.backend.empty())
      return hal::make_error(hal::ErrorCode::kConfig,
                             "--backend goes with --device or --interface, not --rig");
    return from_rig(options.rig);
  }
  const std::string implied = options.device.empty() ? "socketcan" : "slcan";
  if (!options.backend.empty() && options.backend != implied) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "--backend " + options.backend + " does not go with " +
                               (options.device.empty() ? "--interface" : "--device") +
                               " (slcan takes --device, socketcan --interface)");
  }
  if (!options.device.empty()) {
    return slcan(drivers::can::SlcanConfig{.device = options.device, .bitrate = options.bitrate});
  }
  drivers::can::SocketCanConfig config;
  config.interface = options.interface;
  return socketcan(std::move(config));
}

}  // namespace ravon::apps::ptu
