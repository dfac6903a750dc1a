#include <string>

#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::dataset {
namespace {

std::string describe(const ImageStreamEntry& entry, std::string_view file, std::string_view other_file) {
  return std::string(file) + ":" + std::to_string(entry.line) + ": image " + entry.file_name + " at " +
         std::to_string(entry.t_ns) + " ns has no partner with the same time stamp in " +
         std::string(other_file);
}

}  // namespace

hal::Result<PairedIndices> pair_by_timestamp(const std::vector<ImageStreamEntry>& left,
                                             std::string_view left_file,
                                             const std::vector<ImageStreamEntry>& right,
                                             std::string_view right_file, PairingPolicy policy) {
  PairedIndices result;
  if (left.empty() || right.empty()) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           std::string(left.empty() ? left_file : right_file) + ": no images listed");
  }
  const std::int64_t common_first = std::max(left.front().t_ns, right.front().t_ns);
  const std::int64_t common_last = std::min(left.back().t_ns, right.back().t_ns);
  const std::string counts = " (" + std::string(left_file) + " lists " + std::to_string(left.size()) + ", " +
                             std::string(right_file) + " lists " + std::to_string(right.size()) + ")";
  const auto leave_out = [&](const ImageStreamEntry& entry, std::string_view file,
                             std::string_view other) -> hal::Status {
    std::string why = describe(entry, file, other);
    const bool at_an_end = entry.t_ns < common_first || entry.t_ns > common_last;
    if (policy == PairingPolicy::kStrict || (policy == PairingPolicy::kTrimUnmatchedEnds && !at_an_end)) {
      return hal::make_error(hal::ErrorCode::kInvalidData, why + counts);
    }
    result.unpaired.push_back(std::move(why));
    return {};
  };
  std::size_t l = 0;
  std::size_t r = 0;
  while (l < left.size() || r < right.size()) {
    if (l < left.size() && r < right.size() && left[l].t_ns == right[r].t_ns) {
      result.pairs.emplace_back(l++, r++);
    } else if (r == right.size() || (l < left.size() && left[l].t_ns < right[r].t_ns)) {
      if (auto status = leave_out(left[l++], left_file, right_file); !status)
        return tl::unexpected(status.error());
    } else {
      if (auto status = leave_out(right[r++], right_file, left_file); !status)
        return tl::unexpected(status.error());
    }
  }
  if (result.pairs.empty()) {
    return hal::make_error(hal::ErrorCode::kInvalidData, std::string(left_file) + " and " +
                                                             std::string(right_file) +
                                                             " have no time stamp in common" + counts);
  }
  return result;
}

hal::Stamps dataset_stamps(std::int64_t t_ns) {
  hal::Stamps stamps;
  stamps.device.ticks = static_cast<std::uint64_t>(t_ns);
  stamps.device.ticks_per_second = 1'000'000'000;
  stamps.device.counter_bits = 64;
  stamps.host_arrival.ns = t_ns;
  return stamps;
}

}  // namespace ravon::mocks::dataset
