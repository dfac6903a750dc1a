#pragma once
// A shared, zero-copy image handle. Copies share the pixels; when the last copy goes, the owner
// (for example a driver's buffer pool) gets its buffer back through the keep-alive's deleter.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace ravon::hal {

enum class PixelFormat { kMono8, kMono16, kBayerRG8, kBayerGR8, kBayerGB8, kBayerBG8 };

const char* to_string(PixelFormat format);
std::size_t bytes_per_pixel(PixelFormat format);

class Image {
 public:
  Image() = default;

  // Wraps memory that `owner` keeps alive; nothing is copied.
  static Image wrap(const std::uint8_t* data, int width, int height, std::size_t stride, PixelFormat format,
                    std::shared_ptr<const void> owner);
  // Allocates a new zeroed image with a tight stride.
  static Image allocate(int width, int height, PixelFormat format);
  // The pixels copied into a new image of their own (tight stride): for an image kept longer than its
  // owner (a driver's buffer pool) can spare the buffer.
  static Image copy_of(const Image& image);

  bool empty() const { return data_ == nullptr || width_ <= 0 || height_ <= 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t stride() const { return stride_; }
  PixelFormat format() const { return format_; }
  const std::uint8_t* data() const { return data_; }
  const std::uint8_t* row(int y) const { return data_ + static_cast<std::size_t>(y) * stride_; }
  std::size_t size_bytes() const { return stride_ * static_cast<std::size_t>(height_); }
  // Writable access, only for an image this code allocated and has not shared yet.
  std::uint8_t* mutable_data() const { return mutable_data_; }
  long use_count() const { return owner_.use_count(); }

 private:
  std::shared_ptr<const void> owner_;
  const std::uint8_t* data_ = nullptr;
  std::uint8_t* mutable_data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::size_t stride_ = 0;
  PixelFormat format_ = PixelFormat::kMono8;
};

}  // namespace ravon::hal
