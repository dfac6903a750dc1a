// The VO step splits its own work (detection, refinement, the two pyramids) over OpenCV's thread pool in a
// fixed number of chunks, summed in a fixed order, so the number of threads must not change any result.
// Labelled threaded: under TSan it also runs those chunks on real worker threads.
#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>
#include <vector>

#include "synthetic.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

struct VoRun {
  std::vector<Eigen::Matrix4d> poses;
  std::vector<int> features, inliers;
  std::vector<cv::Point2f> last_tracks;
};

VoRun run_on_threads(int threads) {
  const int before = cv::getNumThreads();
  cv::setNumThreads(threads);
  const hal::StereoCalibration calibration = test::rectified_calibration();
  const StereoGeometry geometry = test::geometry_of(calibration);
  test::PlaneScene scene;
  scene.far_texture = test::random_texture({geometry.width, geometry.height}, 31);
  scene.near_texture = test::random_texture({geometry.width, geometry.height}, 32);
  auto vo = StereoOdometry::create(calibration);
  EXPECT_TRUE(vo) << vo.error().message;
  VoRun run;
  cv::Mat left, right;
  double x = 0;
  for (int i = 0; vo && i < 10; ++i) {
    // Steps of 2-8 cm: the reference frame is kept on some and renewed (detection) on others.
    if (i > 0) x += 0.02 * (1 + i % 4);
    test::render(scene, geometry, x, left, right);
    const StepResult result = vo->step(left, right, static_cast<std::uint64_t>(i));
    EXPECT_TRUE(result.ok) << i << ": " << to_string(result.failure);
    run.poses.push_back(result.camera_pose.matrix());
    run.features.push_back(vo->report().features);
    run.inliers.push_back(vo->report().inliers);
  }
  if (vo) {
    for (const TrackReport& track : vo->report().tracks) run.last_tracks.push_back(track.current);
  }
  cv::setNumThreads(before);
  return run;
}

TEST(VoThreadCount, OneThreadAndTwoGiveTheSamePosesBitForBit) {
  const VoRun one = run_on_threads(1);
  const VoRun two = run_on_threads(2);
  ASSERT_EQ(one.poses.size(), 10u);
  ASSERT_EQ(two.poses.size(), one.poses.size());
  for (std::size_t i = 0; i < one.poses.size(); ++i) {
    EXPECT_EQ(one.poses[i], two.poses[i]) << "frame " << i;
    EXPECT_EQ(one.features[i], two.features[i]) << "frame " << i;
    EXPECT_EQ(one.inliers[i], two.inliers[i]) << "frame " << i;
  }
  EXPECT_GT(one.inliers.back(), 50);
  ASSERT_EQ(one.last_tracks.size(), two.last_tracks.size());
  for (std::size_t i = 0; i < one.last_tracks.size(); ++i) EXPECT_EQ(one.last_tracks[i], two.last_tracks[i]);
}

}  // namespace
}  // namespace ravon::vo
