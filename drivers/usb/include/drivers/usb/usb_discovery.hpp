#pragma once
// USB devices a rig may use, found with libusb: USB3 Vision cameras (driven by Aravis), gs_usb CAN
// adapters (candleLight firmware) and SLCAN-class serial CAN adapters.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hal/result.hpp"

namespace ravon::usb {

enum class DeviceRole { kUsb3VisionCamera, kGsUsbCanAdapter, kSlcanCanAdapter };
const char* to_string(DeviceRole role);

struct InterfaceClass {
  std::uint8_t class_code = 0;
  std::uint8_t subclass = 0;
  std::uint8_t protocol = 0;
};

// What the descriptors say, without opening the device.
struct DescriptorSummary {
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::vector<InterfaceClass> interfaces;  // of the active (or first) configuration
};

struct Classification {
  DeviceRole role;
  std::string kind;  // "candleLight (gs_usb)", "CANable (slcan firmware)", "USB3 Vision", ...
};

// A USB3 Vision device has an interface of class 0xEF, subclass 0x05; CAN adapters are known by
// vendor and product id (the Linux gs_usb table and the common SLCAN adapters).
std::optional<Classification> classify(const DescriptorSummary& summary);

struct UsbDeviceOfInterest {
  Classification classification;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  int bus = 0;
  int address = 0;
  std::string port_path;  // "1-2.3"
  // Read from the device's string descriptors, which needs opening it; empty when that fails.
  std::string manufacturer;
  std::string product;
  std::string serial;
  std::string strings_error;  // why the strings could not be read, if so
};

// Every USB device of interest on this host. An error only when libusb itself cannot start.
hal::Result<std::vector<UsbDeviceOfInterest>> find_usb_devices_of_interest();

}  // namespace ravon::usb
