#include <gtest/gtest.h>

#include "drivers/usb/usb_discovery.hpp"

namespace ravon::usb {
namespace {

TEST(ClassifyUsbDevice, AUsb3VisionInterfaceMakesACameraWhateverTheVendor) {
  const DescriptorSummary camera{0x1234, 0x5678, {{0xef, 0x05, 0x00}, {0xef, 0x05, 0x02}}};
  const auto classification = classify(camera);
  ASSERT_TRUE(classification);
  EXPECT_EQ(classification->role, DeviceRole::kUsb3VisionCamera);
}

TEST(ClassifyUsbDevice, KnowsTheGsUsbAndSlcanAdapters) {
  const auto candle = classify({0x1d50, 0x606f, {{0xff, 0xff, 0xff}}});
  ASSERT_TRUE(candle);
  EXPECT_EQ(candle->role, DeviceRole::kGsUsbCanAdapter);
  const auto canable = classify({0x16d0, 0x117e, {{0x02, 0x02, 0x01}}});
  ASSERT_TRUE(canable);
  EXPECT_EQ(canable->role, DeviceRole::kSlcanCanAdapter);
}

TEST(ClassifyUsbDevice, LeavesOtherDevicesOut) {
  EXPECT_FALSE(classify({0x046d, 0xc31c, {{0x03, 0x01, 0x01}}}));
  // The Miscellaneous class alone (an IAD device such as a webcam) is no USB3 Vision camera.
  EXPECT_FALSE(classify({0x046d, 0x0825, {{0xef, 0x02, 0x01}, {0x0e, 0x01, 0x00}}}));
}

}  // namespace
}  // namespace ravon::usb
