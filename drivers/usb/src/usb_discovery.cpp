#include "drivers/usb/usb_discovery.hpp"

#include <libusb.h>

#include <memory>

namespace ravon::usb {
namespace {

struct ContextExit {
  void operator()(libusb_context* context) const { libusb_exit(context); }
};
struct ListFree {
  void operator()(libusb_device** list) const { libusb_free_device_list(list, 1); }
};
struct ConfigFree {
  void operator()(libusb_config_descriptor* config) const { libusb_free_config_descriptor(config); }
};
struct HandleClose {
  void operator()(libusb_device_handle* handle) const { libusb_close(handle); }
};

DescriptorSummary summarise(libusb_device* device, const libusb_device_descriptor& descriptor) {
  DescriptorSummary summary{descriptor.idVendor, descriptor.idProduct, {}};
  libusb_config_descriptor* raw = nullptr;
  if (libusb_get_active_config_descriptor(device, &raw) != 0 &&
      libusb_get_config_descriptor(device, 0, &raw) != 0) {
    return summary;
  }
  std::unique_ptr<libusb_config_descriptor, ConfigFree> config(raw);
  for (int i = 0; i < config->bNumInterfaces; ++i) {
    const libusb_interface& interface = config->interface[i];
    for (int alt = 0; alt < interface.num_altsetting; ++alt) {
      const libusb_interface_descriptor& setting = interface.altsetting[alt];
      summary.interfaces.push_back(
          InterfaceClass{setting.bInterfaceClass, setting.bInterfaceSubClass, setting.bInterfaceProtocol});
    }
  }
  return summary;
}

std::string port_path(libusb_device* device) {
  std::uint8_t ports[8];
  const int depth = libusb_get_port_numbers(device, ports, 8);
  std::string path = std::to_string(libusb_get_bus_number(device));
  for (int i = 0; i < depth; ++i) path += (i == 0 ? "-" : ".") + std::to_string(ports[i]);
  return path;
}

std::string read_string(libusb_device_handle* handle, std::uint8_t index) {
  if (index == 0) return {};
  unsigned char text[256];
  const int length = libusb_get_string_descriptor_ascii(handle, index, text, sizeof(text));
  return length > 0 ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(length)) : "";
}

void read_strings(libusb_device* device, const libusb_device_descriptor& descriptor,
                  UsbDeviceOfInterest& out) {
  libusb_device_handle* raw = nullptr;
  if (const int status = libusb_open(device, &raw); status != 0) {
    out.strings_error = libusb_error_name(status);
    return;
  }
  std::unique_ptr<libusb_device_handle, HandleClose> handle(raw);
  out.manufacturer = read_string(handle.get(), descriptor.iManufacturer);
  out.product = read_string(handle.get(), descriptor.iProduct);
  out.serial = read_string(handle.get(), descriptor.iSerialNumber);
}

}  // namespace

hal::Result<std::vector<UsbDeviceOfInterest>> find_usb_devices_of_interest() {
  libusb_context* raw_context = nullptr;
  if (const int status = libusb_init(&raw_context); status != 0) {
    return hal::make_error(hal::ErrorCode::kIo,
                           std::string("libusb cannot start: ") + libusb_error_name(status));
  }
  std::unique_ptr<libusb_context, ContextExit> context(raw_context);
  libusb_device** raw_list = nullptr;
  const ssize_t count = libusb_get_device_list(context.get(), &raw_list);
  if (count < 0) {
    return hal::make_error(hal::ErrorCode::kIo, std::string("libusb cannot list devices: ") +
                                                    libusb_error_name(static_cast<int>(count)));
  }
  std::unique_ptr<libusb_device*, ListFree> list(raw_list);
  std::vector<UsbDeviceOfInterest> found;
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device* device = raw_list[i];
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(device, &descriptor) != 0) continue;
    const std::optional<Classification> classification = classify(summarise(device, descriptor));
    if (!classification) continue;
    UsbDeviceOfInterest entry{*classification,
                              descriptor.idVendor,
                              descriptor.idProduct,
                              libusb_get_bus_number(device),
                              libusb_get_device_address(device),
                              port_path(device),
                              {},
                              {},
                              {},
                              {}};
    read_strings(device, descriptor, entry);
    found.push_back(std::move(entry));
  }
  return found;
}

}  // namespace ravon::usb
