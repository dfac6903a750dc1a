// ravon-devices: what a rig would use on this host, with a clear line for what is missing.
//  - GigE Vision and USB3 Vision cameras that Aravis finds (vendor, model, serial, address);
//  - CAN network interfaces (SocketCAN: can*, vcan*, slcan*);
//  - USB devices of interest found by libusb: USB3 Vision cameras and USB-CAN adapters (gs_usb
//    candleLight, SLCAN-class serial adapters).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "drivers/aravis/discovery.hpp"
#include "drivers/usb/usb_discovery.hpp"

namespace {

constexpr int kArphrdCan = 280;  // ARPHRD_CAN in <linux/if_arp.h>

void list_cameras() {
  std::printf("Cameras (Aravis, GigE Vision and USB3 Vision):\n");
  const auto cameras = ravon::aravis::list_visible_cameras();
  for (const auto& camera : cameras) {
    std::printf("  %s %s %s, serial %s, address %s (id %s)\n", camera.protocol.c_str(), camera.vendor.c_str(),
                camera.model.c_str(), camera.serial.c_str(), camera.address.c_str(),
                camera.device_id.c_str());
  }
  if (cameras.empty()) std::printf("  MISSING: no camera answered Aravis's discovery\n");
}

void list_can_interfaces() {
  std::printf("CAN network interfaces (SocketCAN):\n");
  std::vector<std::string> found;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/sys/class/net", error)) {
    std::ifstream type_file(entry.path() / "type");
    int type = 0;
    if (!(type_file >> type) || type != kArphrdCan) continue;
    std::ifstream state_file(entry.path() / "operstate");
    std::string state = "unknown";
    state_file >> state;
    found.push_back(entry.path().filename().string() + " (" + state + ")");
  }
  for (const std::string& line : found) std::printf("  %s\n", line.c_str());
  if (found.empty()) {
    const bool kernel_can = std::filesystem::exists("/proc/net/can");
    std::printf("  MISSING: no CAN interface%s\n",
                kernel_can
                    ? ""
                    : " (this kernel has no AF_CAN: load can, can-raw and a driver such as vcan or gs_usb)");
  }
}

void list_usb_devices() {
  std::printf("USB devices of interest (libusb):\n");
  auto devices = ravon::usb::find_usb_devices_of_interest();
  if (!devices) {
    std::printf("  MISSING: %s\n", devices.error().message.c_str());
    return;
  }
  bool camera = false, adapter = false;
  for (const auto& device : *devices) {
    camera = camera || device.classification.role == ravon::usb::DeviceRole::kUsb3VisionCamera;
    adapter = adapter || device.classification.role != ravon::usb::DeviceRole::kUsb3VisionCamera;
    std::printf("  %s: %s %04x:%04x, bus %d address %d, port %s", to_string(device.classification.role),
                device.classification.kind.c_str(), device.vendor_id, device.product_id, device.bus,
                device.address, device.port_path.c_str());
    if (device.strings_error.empty()) {
      std::printf(", %s %s, serial %s\n", device.manufacturer.c_str(), device.product.c_str(),
                  device.serial.c_str());
    } else {
      std::printf(" (strings unreadable: %s)\n", device.strings_error.c_str());
    }
  }
  if (!camera) std::printf("  MISSING: no USB3 Vision camera\n");
  if (!adapter) std::printf("  MISSING: no USB-CAN adapter (gs_usb or SLCAN)\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "List the cameras, CAN interfaces and USB devices a ravon rig would use, and what is missing."};
  bool cameras = false, can = false, usb = false;
  app.add_flag("--cameras", cameras, "List the cameras (without any of these flags: list everything)");
  app.add_flag("--can", can, "List the CAN network interfaces");
  app.add_flag("--usb", usb, "List the USB devices of interest");
  CLI11_PARSE(app, argc, argv);
  const bool all = !cameras && !can && !usb;
  if (all || cameras) list_cameras();
  if (all || can) list_can_interfaces();
  if (all || usb) list_usb_devices();
  return 0;
}
