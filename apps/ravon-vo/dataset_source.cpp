#include <cstdlib>

#include "frame_source.hpp"
#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/stereo_dataset.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "vo/hal_transform.hpp"

namespace ravon::apps {
namespace {

// A KITTI or ASL folder, or a ravon recording. A recording's pairs carry the device and host stamps the
// cameras gave (cam0/stamps.csv), and are mapped onto system time as the live run mapped them.
class DatasetSource : public FrameSource {
 public:
  DatasetSource(mocks::dataset::StereoDataset dataset, bool recorded_stamps)
      : dataset_(std::move(dataset)), recorded_stamps_(recorded_stamps) {}
  SourceClock clock() const override {
    return recorded_stamps_ ? SourceClock::kSimulated : SourceClock::kDataset;
  }
  const hal::StereoCalibration& calibration() const override { return dataset_.calibration; }
  TruthFrame truth_frame() const override {
    return dataset_.ground_truth_frame == mocks::dataset::GroundTruthFrame::kLeftCamera
               ? TruthFrame::kLeftCamera
               : TruthFrame::kVehicle;
  }
  std::size_t frame_count() const override { return dataset_.pairs.size(); }
  std::string description() const override { return dataset_.description; }

  hal::Result<SourceFrame> next() override {
    if (next_ >= dataset_.pairs.size()) return hal::make_error(hal::ErrorCode::kEndOfStream, "no more pairs");
    const auto& pair = dataset_.pairs[next_++];
    const int w = dataset_.calibration.left.width, h = dataset_.calibration.left.height;
    SourceFrame frame;
    frame.stereo.sequence = pair.sequence;
    // A recording's unreadable pair goes on at its arrival on the system clock; the others are mapped.
    frame.t_ns = !recorded_stamps_ && pair.left_stamps.device.ticks > 0
                     ? static_cast<std::int64_t>(pair.left_stamps.device.ticks)
                     : pair.left_stamps.host_arrival.ns;
    auto left = left_reader_.read(pair.left_file, w, h);
    if (!left) {
      frame.unreadable = left.error().message;
      return frame;
    }
    auto right = right_reader_.read(pair.right_file, w, h);
    if (!right) {
      frame.unreadable = right.error().message;
      return frame;
    }
    frame.stereo.left = {*left, pair.left_stamps, pair.left_frame_id};
    frame.stereo.right = {*right, pair.right_stamps, pair.right_frame_id};
    frame.truth = truth_at(frame.t_ns);
    return frame;
  }

 private:
  // The ground-truth pose nearest in time, within 10 ms.
  std::optional<Eigen::Isometry3d> truth_at(std::int64_t t_ns) {
    const auto& gt = dataset_.ground_truth;
    while (truth_index_ + 1 < gt.size() &&
           std::llabs(gt[truth_index_ + 1].t_ns - t_ns) <= std::llabs(gt[truth_index_].t_ns - t_ns)) {
      ++truth_index_;
    }
    if (truth_index_ >= gt.size() || std::llabs(gt[truth_index_].t_ns - t_ns) > 10'000'000)
      return std::nullopt;
    return vo::to_isometry(gt[truth_index_].pose);
  }

  mocks::dataset::StereoDataset dataset_;
  bool recorded_stamps_ = false;
  mocks::dataset::ImageFileReader left_reader_, right_reader_;
  std::size_t next_ = 0;
  std::size_t truth_index_ = 0;
};

}  // namespace

hal::Result<std::unique_ptr<FrameSource>> open_dataset(const std::filesystem::path& folder) {
  auto dataset = mocks::recording::load_stereo_source(folder);
  if (!dataset) return tl::unexpected(dataset.error());
  const auto recording = mocks::recording::RecordingReader::open(folder);
  const bool recorded_stamps =
      recording && std::filesystem::exists(recording->root() / "cam0" / "stamps.csv");
  return std::make_unique<DatasetSource>(std::move(*dataset), recorded_stamps);
}

}  // namespace ravon::apps
