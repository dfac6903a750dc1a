// ravon-devices' libusb part against devices emulated in user space by umockdev (Debian's umockdev):
// data/rig_devices.umockdev holds a candleLight gs_usb adapter (1d50:606f), a USB3 Vision camera
// (2676:ba02, interfaces of class 0xEF subclass 0x05), a CANable with slcan firmware (16d0:117e, CDC ACM)
// and a keyboard (046d:c31c) that must be left out. The emulation has no device nodes, so the string
// descriptors are unreadable and the listing says so.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace {

struct PipeClose {
  void operator()(FILE* pipe) const { pclose(pipe); }
};

std::string run(const std::string& command) {
  // umockdev-run preloads its library ahead of everything, ASan's runtime included; an ASan build of
  // ravon-devices must be told that this order is fine.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string options = std::string(asan != nullptr ? asan : "") + ":verify_asan_link_order=0";
  setenv("ASAN_OPTIONS", options.c_str(), 1);
  std::unique_ptr<FILE, PipeClose> pipe(popen(command.c_str(), "r"));
  std::string output;
  if (!pipe) return output;
  char chunk[512];
  while (std::fgets(chunk, sizeof(chunk), pipe.get()) != nullptr) output += chunk;
  return output;
}

bool umockdev_available() {
  return std::system("command -v umockdev-run > /dev/null 2>&1") == 0;
}

TEST(RavonDevicesUsb, ListsTheEmulatedCameraAndAdaptersAndNothingElse) {
  if (!umockdev_available()) GTEST_SKIP() << "umockdev-run is not installed (Debian package umockdev)";
  const std::string devices = std::string(RAVON_SOURCE_DIR) + "/tests/usb/data/rig_devices.umockdev";
  const std::string output = run("umockdev-run -d " + devices + " -- " + RAVON_DEVICES + " --usb 2>&1");
  EXPECT_NE(output.find("USB3 Vision camera: USB3 Vision 2676:ba02, bus 1 address 3"), std::string::npos)
      << output;
  EXPECT_NE(output.find("gs_usb CAN adapter: candleLight / CANtact (gs_usb) 1d50:606f, bus 1 address 2"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("SLCAN CAN adapter: CANable (slcan firmware) 16d0:117e, bus 1 address 4"),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("046d:c31c"), std::string::npos) << output;
  EXPECT_EQ(output.find("MISSING"), std::string::npos) << output;
}

TEST(RavonDevicesUsb, SaysWhatIsMissingWhenNoDeviceIsThere) {
  if (!umockdev_available()) GTEST_SKIP() << "umockdev-run is not installed (Debian package umockdev)";
  // An empty test bed: umockdev-run with no device.
  const std::string output = run(std::string("umockdev-run -- ") + RAVON_DEVICES + " --usb 2>&1");
  EXPECT_NE(output.find("MISSING: no USB3 Vision camera"), std::string::npos) << output;
  EXPECT_NE(output.find("MISSING: no USB-CAN adapter (gs_usb or SLCAN)"), std::string::npos) << output;
}

}  // namespace
