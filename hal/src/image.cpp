#include "hal/image.hpp"

#include <cstring>
#include <vector>

namespace ravon::hal {

std::size_t bytes_per_pixel(PixelFormat format) {
  return format == PixelFormat::kMono16 ? 2 : 1;
}

Image Image::wrap(const std::uint8_t* data, int width, int height, std::size_t stride, PixelFormat format,
                  std::shared_ptr<const void> owner) {
  Image image;
  image.owner_ = std::move(owner);
  image.data_ = data;
  image.width_ = width;
  image.height_ = height;
  image.stride_ = stride;
  image.format_ = format;
  return image;
}

Image Image::allocate(int width, int height, PixelFormat format) {
  const std::size_t stride = static_cast<std::size_t>(width) * bytes_per_pixel(format);
  auto storage = std::make_shared<std::vector<std::uint8_t>>(stride * static_cast<std::size_t>(height));
  Image image = wrap(storage->data(), width, height, stride, format, storage);
  image.mutable_data_ = storage->data();
  return image;
}

Image Image::copy_of(const Image& image) {
  if (image.empty()) return {};
  Image copy = allocate(image.width(), image.height(), image.format());
  const std::size_t row_bytes = copy.stride();
  for (int y = 0; y < image.height(); ++y) {
    std::memcpy(copy.mutable_data_ + static_cast<std::size_t>(y) * row_bytes, image.row(y), row_bytes);
  }
  return copy;
}

}  // namespace ravon::hal
