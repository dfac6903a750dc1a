#pragma once
// The modes the disturber sweeps (ravon-sweep, ravon-kitti-filter) run the VO in on the same frames.
#include <utility>
#include <vector>

namespace ravon::eval {

enum class FilterMode {
  kOff,     // vision only
  kOn,      // the wheel odometry's prediction and gate
  kOracle,  // the same prediction, the gate replaced by the disturber mask (MaskOracle): a control
};

constexpr const char* to_string(FilterMode mode) {
  switch (mode) {
    case FilterMode::kOff:
      return "off";
    case FilterMode::kOn:
      return "on";
    case FilterMode::kOracle:
      return "oracle";
  }
  return "?";
}

// A sweep cell's results per mode in table order: its `off` and `on`, and its optional `oracle` where it ran.
template <typename Cell>
auto modes_of(const Cell& cell) {
  std::vector<std::pair<FilterMode, const decltype(cell.off)*>> modes{{FilterMode::kOff, &cell.off},
                                                                      {FilterMode::kOn, &cell.on}};
  if (cell.oracle) modes.emplace_back(FilterMode::kOracle, &*cell.oracle);
  return modes;
}

}  // namespace ravon::eval
