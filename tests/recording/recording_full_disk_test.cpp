// A full disk and a file-size limit stop the recording with a clear error, and leave what was written
// readable.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>

#include "../dataset/temp_folder.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/recording/recording_writer.hpp"
#include "recording_fixtures.hpp"

namespace ravon::mocks::recording {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr int kSide = 256;

// Noise does not compress, so every pair costs about 2 x 64 KiB of disk.
hal::StereoFrame noisy_frame(int index, std::mt19937& random) {
  hal::StereoFrame frame = testing::stereo_frame(index, kSide, kSide);
  for (hal::CameraFrame* side : {&frame.left, &frame.right}) {
    side->image = hal::Image::allocate(kSide, kSide, hal::PixelFormat::kMono8);
    for (std::size_t i = 0; i < side->image.size_bytes(); ++i) {
      side->image.mutable_data()[i] = static_cast<std::uint8_t>(random());
    }
  }
  return frame;
}

class TmpfsMount {
 public:
  explicit TmpfsMount(const fs::path& folder) : folder_(folder) {
    fs::create_directories(folder_);
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", 0, "size=2m") != 0) error_ = std::strerror(errno);
  }
  ~TmpfsMount() {
    if (error_.empty()) ::umount2(folder_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  const std::string& error() const { return error_; }

 private:
  fs::path folder_;
  std::string error_;
};

struct Written {
  int pairs = 0;
  int wheel_samples = 0;
  hal::Error failure;
};

// Writes pairs and wheel samples until the first failure.
Written write_until_failure(RecordingWriter& writer) {
  std::mt19937 random(7);
  Written written;
  for (int i = 0; i < 1000; ++i) {
    auto frame = writer.write_stereo_frame(noisy_frame(i, random));
    if (!frame) {
      written.failure = frame.error();
      return written;
    }
    ++written.pairs;
    for (int k = 0; k < 20; ++k) {
      auto wheel = writer.write_wheel_sample(testing::wheel_sample(i * 20 + k));
      if (!wheel) {
        written.failure = wheel.error();
        return written;
      }
      ++written.wheel_samples;
    }
  }
  written.failure = {hal::ErrorCode::kTimeout, "never failed"};
  return written;
}

void expect_readable(const fs::path& root, const Written& written) {
  auto reader = RecordingReader::open(root);
  ASSERT_TRUE(reader);
  auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  EXPECT_EQ(stereo->pairs.size(), static_cast<std::size_t>(written.pairs));
  dataset::PlaybackStereoCamera camera(std::move(*stereo));
  ASSERT_TRUE(camera.start());
  for (int i = 0; i < written.pairs; ++i) {
    auto frame = camera.receive(0ms);
    ASSERT_TRUE(frame) << frame.error().message;
  }
  auto samples = reader->wheel_samples();
  ASSERT_TRUE(samples) << samples.error().message;
  EXPECT_EQ(samples->size(), static_cast<std::size_t>(written.wheel_samples));
}

TEST(FullDisk, TmpfsRunningFullStopsWithNoSpaceLeftAndStaysReadable) {
  mocks::testing::TempFolder temp;
  TmpfsMount disk(temp.path() / "disk");
  if (!disk.error().empty())
    GTEST_SKIP() << "cannot mount a 2 MiB tmpfs here (" << disk.error() << "); needs root";
  const fs::path root = temp.path() / "disk" / "recording";
  auto writer = RecordingWriter::create(root);
  ASSERT_TRUE(writer) << writer.error().message;
  ASSERT_TRUE(writer->write_calibration(testing::raw_calibration(kSide, kSide)));

  const Written written = write_until_failure(*writer);
  EXPECT_EQ(written.failure.code, hal::ErrorCode::kIo);
  EXPECT_NE(written.failure.message.find("No space left on device"), std::string::npos)
      << written.failure.message;
  EXPECT_NE(written.failure.message.find(root.string()), std::string::npos) << written.failure.message;
  EXPECT_GT(written.pairs, 3);

  auto after = writer->write_wheel_sample(testing::wheel_sample(0));
  ASSERT_FALSE(after);
  EXPECT_NE(after.error().message.find("recording stopped after an earlier error"), std::string::npos);
  expect_readable(root, written);
}

// RLIMIT_FSIZE cuts a CSV row in the middle (a short write, then EFBIG): the partial row is removed again.
TEST(FullDisk, FileSizeLimitCutsNoRowInHalf) {
  mocks::testing::TempFolder temp;
  const fs::path root = temp.path() / "recording";
  auto writer = RecordingWriter::create(root);
  ASSERT_TRUE(writer);
  ASSERT_TRUE(writer->write_calibration(testing::raw_calibration(kSide, kSide)));
  std::mt19937 random(3);
  ASSERT_TRUE(writer->write_stereo_frame(noisy_frame(0, random)));

  rlimit previous{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &previous), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = previous;
  limited.rlim_cur = 3000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  Written written;
  written.pairs = 1;
  for (int i = 0; i < 1000; ++i) {
    auto status = writer->write_wheel_sample(testing::wheel_sample(i));
    if (!status) {
      written.failure = status.error();
      break;
    }
    ++written.wheel_samples;
  }
  ::setrlimit(RLIMIT_FSIZE, &previous);
  std::signal(SIGXFSZ, previous_handler);

  EXPECT_EQ(written.failure.code, hal::ErrorCode::kIo);
  EXPECT_NE(written.failure.message.find("wheels0/data.csv: File too large"), std::string::npos)
      << written.failure.message;
  EXPECT_GT(written.wheel_samples, 5);
  EXPECT_LE(fs::file_size(root / "wheels0" / "data.csv"), 3000u);
  expect_readable(root, written);
}

}  // namespace
}  // namespace ravon::mocks::recording
