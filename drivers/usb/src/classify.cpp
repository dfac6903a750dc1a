#include <array>

#include "drivers/usb/usb_discovery.hpp"

namespace ravon::usb {
namespace {

struct KnownAdapter {
  std::uint16_t vendor_id;
  std::uint16_t product_id;
  DeviceRole role;
  const char* kind;
};

constexpr std::array<KnownAdapter, 7> kKnownAdapters{{
    // The Linux gs_usb driver's device table.
    {0x1d50, 0x606f, DeviceRole::kGsUsbCanAdapter, "candleLight / CANtact (gs_usb)"},
    {0x1209, 0x2323, DeviceRole::kGsUsbCanAdapter, "candleLight (gs_usb)"},
    {0x1cd2, 0x606f, DeviceRole::kGsUsbCanAdapter, "CES CANext FD (gs_usb)"},
    {0x16d0, 0x10b8, DeviceRole::kGsUsbCanAdapter, "ABE CANdebugger FD (gs_usb)"},
    // Serial adapters that speak the SLCAN (Lawicel) ASCII protocol.
    {0x16d0, 0x117e, DeviceRole::kSlcanCanAdapter, "CANable (slcan firmware)"},
    {0x0403, 0xffa8, DeviceRole::kSlcanCanAdapter, "Lawicel CANUSB (slcan)"},
    {0x04d8, 0x000a, DeviceRole::kSlcanCanAdapter, "USBtin (slcan)"},
}};

constexpr std::uint8_t kMiscellaneousClass = 0xef;
constexpr std::uint8_t kUsb3VisionSubclass = 0x05;

}  // namespace

const char* to_string(DeviceRole role) {
  switch (role) {
    case DeviceRole::kUsb3VisionCamera:
      return "USB3 Vision camera";
    case DeviceRole::kGsUsbCanAdapter:
      return "gs_usb CAN adapter";
    case DeviceRole::kSlcanCanAdapter:
      return "SLCAN CAN adapter";
  }
  return "unknown";
}

std::optional<Classification> classify(const DescriptorSummary& summary) {
  for (const InterfaceClass& interface : summary.interfaces) {
    if (interface.class_code == kMiscellaneousClass && interface.subclass == kUsb3VisionSubclass) {
      return Classification{DeviceRole::kUsb3VisionCamera, "USB3 Vision"};
    }
  }
  for (const KnownAdapter& adapter : kKnownAdapters) {
    if (adapter.vendor_id == summary.vendor_id && adapter.product_id == summary.product_id) {
      return Classification{adapter.role, adapter.kind};
    }
  }
  return std::nullopt;
}

}  // namespace ravon::usb
