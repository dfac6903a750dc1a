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

TEST(Image, CopyOfLetsThePoolBufferGoAndKeepsThePixels) {
  std::vector<std::uint8_t> pool_buffer(8 * 3, 0);  // a padded stride of 8 for 5 pixels
  for (std::size_t i = 0; i < pool_buffer.size(); ++i) pool_buffer[i] = static_cast<std::uint8_t>(i);
  int returned = 0;
  Image copy;
  {
    auto owner = std::shared_ptr<const void>(pool_buffer.data(), [&](const void*) { ++returned; });
    const Image lent = Image::wrap(pool_buffer.data(), 5, 3, 8, PixelFormat::kMono8, std::move(owner));
    copy = Image::copy_of(lent);
  }
  EXPECT_EQ(returned, 1) << "the copy holds no reference to the pool's buffer";
  EXPECT_EQ(copy.stride(), 5u);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(copy.row(y)[x], pool_buffer[static_cast<std::size_t>(y * 8 + x)]);
  }
  EXPECT_TRUE(Image::copy_of(Image()).empty());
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
