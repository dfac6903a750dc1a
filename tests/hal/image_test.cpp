#include "hal/image.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ravon::hal {
namespace {

TEST(Image, WrapSharesPixelsAndReturnsBufferWhenLastHolderLetsGo) {
  std::vector<std::uint8_t> pool_buffer(16 * 4, 7);
  int returned = 0;
  {
    auto owner = std::shared_ptr<const void>(pool_buffer.data(), [&](const void*) { ++returned; });
    Image a = Image::wrap(pool_buffer.data(), 16, 4, 16, PixelFormat::kMono8, std::move(owner));
    Image b = a;
    EXPECT_EQ(a.data(), pool_buffer.data());
    EXPECT_EQ(b.data(), a.data());
    EXPECT_EQ(a.use_count(), 2);
    a = Image();
    EXPECT_EQ(returned, 0);
    EXPECT_EQ(b.row(2)[3], 7);
  }
  EXPECT_EQ(returned, 1);
}

TEST(Image, AllocateGivesTightStrideAndWritablePixels) {
  Image mono16 = Image::allocate(10, 3, PixelFormat::kMono16);
  EXPECT_EQ(mono16.stride(), 20u);
  EXPECT_EQ(mono16.size_bytes(), 60u);
  ASSERT_NE(mono16.mutable_data(), nullptr);
  mono16.mutable_data()[59] = 42;
  EXPECT_EQ(mono16.row(2)[19], 42);
  EXPECT_FALSE(mono16.empty());
}

TEST(Image, DefaultIsEmptyAndWrappedImageIsReadOnly) {
  EXPECT_TRUE(Image().empty());
  std::vector<std::uint8_t> bytes(4);
  Image wrapped = Image::wrap(bytes.data(), 2, 2, 2, PixelFormat::kBayerRG8, nullptr);
  EXPECT_EQ(wrapped.mutable_data(), nullptr);
  EXPECT_STREQ(to_string(wrapped.format()), "BayerRG8");
}

}  // namespace
}  // namespace ravon::hal
