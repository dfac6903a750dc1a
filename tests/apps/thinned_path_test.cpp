// The top view's path of a long run: bounded, evenly thinned, and starting where the run started.
#include "thinned_path.hpp"

#include <gtest/gtest.h>

namespace ravon::apps {
namespace {

Eigen::Isometry3d at(double x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = x;
  return pose;
}

TEST(ThinnedPath, KeepsEveryPoseOfAShortRun) {
  ThinnedPath path;
  for (int i = 0; i < 100; ++i) path.add(at(i));
  const eval::Trajectory kept = path.poses();
  ASSERT_EQ(kept.size(), 100u);
  EXPECT_EQ(kept[57].translation().x(), 57);
}

TEST(ThinnedPath, ALongRunIsThinnedEvenlyWithinABound) {
  ThinnedPath path;
  const int poses = 100'000;  // almost 3 hours at 10 Hz
  for (int i = 0; i < poses; ++i) path.add(at(i));
  const eval::Trajectory kept = path.poses();
  ASSERT_GE(kept.size(), 2048u);
  ASSERT_LE(kept.size(), 4096u);
  EXPECT_EQ(kept.front().translation().x(), 0);
  // One stride between all kept poses, and the last within a stride of the end.
  const double stride = kept[1].translation().x() - kept[0].translation().x();
  for (std::size_t i = 1; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].translation().x() - kept[i - 1].translation().x(), stride) << i;
  }
  EXPECT_GT(kept.back().translation().x(), poses - 1 - stride);
}

}  // namespace
}  // namespace ravon::apps
