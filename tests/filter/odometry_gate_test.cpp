// The gate on synthetic tracks with known outliers, and the distrust of scripted wrong odometry.
#include "vo/odometry_gate.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "synthetic_tracks.hpp"
#include "vo/odometry_delta.hpp"

namespace {

using namespace ravon::vo;
using namespace ravon::vo::testing;

struct Counts {
  int true_positive = 0, false_positive = 0, false_negative = 0, unclassified = 0;
};

Counts score(const std::vector<TrackClass>& verdicts, const std::vector<bool>& outlier) {
  Counts c;
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    if (verdicts[k] == TrackClass::kUnclassified) ++c.unclassified;
    const bool rejected = verdicts[k] == TrackClass::kWrongFlow;
    if (rejected && outlier[k]) ++c.true_positive;
    if (rejected && !outlier[k]) ++c.false_positive;
    if (!rejected && outlier[k]) ++c.false_negative;
  }
  return c;
}

// Every fourth track is moved by an independent motion of 3-15 px in the current image.
std::vector<bool> disturb(std::vector<Correspondence>& tracks, const StereoGeometry& g, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shift(3, 15), sign(-1, 1);
  std::vector<bool> outlier(tracks.size(), false);
  for (std::size_t k = 0; k < tracks.size(); k += 4) {
    const double magnitude = shift(rng);  // drawn first, in its own statement (operands are unsequenced)
    const double du = sign(rng) < 0 ? -magnitude : magnitude;
    tracks[k].current.u_left += du;
    tracks[k].current.u_right += du;
    tracks[k].current_point = g.triangulate(tracks[k].current, 0);
    outlier[k] = true;
  }
  return outlier;
}

OdometryDelta straight(double metres) {
  OdometryDelta d;
  d.forward_m = metres;
  d.interval_s = 0.1;
  d.covariance = Eigen::Vector3d(1e-4 * metres, 1e-5 * metres, 1e-5 * metres).asDiagonal();
  return d;
}

class GateTest : public ::testing::Test {
 protected:
  StereoGeometry geometry = test_geometry();
  OdometryGate gate{GateParams{}, OdometryParams{}, geometry};
};

TEST_F(GateTest, RejectsIndependentlyMovingTracksAndKeepsTheStaticScene) {
  const OdometryDelta odometry = straight(0.3);
  const MotionPrior prior = camera_prior(odometry, test_vehicle_from_camera());
  auto tracks = static_scene(geometry, prior.camera_delta, 200, 3);
  const auto outlier = disturb(tracks, geometry, 4);
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  const Counts c = score(verdicts, outlier);
  EXPECT_TRUE(gate.prior_trusted());
  EXPECT_EQ(c.unclassified, 0);
  EXPECT_EQ(c.false_negative, 0);
  EXPECT_EQ(c.false_positive, 0);
  EXPECT_EQ(c.true_positive, 50);
}

TEST_F(GateTest, TheRefinedPassAbsorbsThePitchThatPlanarOdometryCannotSee) {
  // The ground tilts the camera by half a degree between the frames: ~4.5 px of flow that the planar
  // odometry does not predict. The static scene must still pass, the 3-15 px disturbers must not.
  const OdometryDelta odometry = straight(0.3);
  const MotionPrior prior = camera_prior(odometry, test_vehicle_from_camera());
  Eigen::Isometry3d pitched = Eigen::Isometry3d::Identity();
  pitched.linear() = Eigen::AngleAxisd(0.0087, Eigen::Vector3d::UnitX()).toRotationMatrix();
  auto tracks = static_scene(geometry, pitched * prior.camera_delta, 200, 5);
  const auto outlier = disturb(tracks, geometry, 6);
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  const Counts c = score(verdicts, outlier);
  EXPECT_TRUE(gate.outcome().refined);
  EXPECT_LE(c.false_positive, 4);
  EXPECT_GE(c.true_positive, 48);
}

// Tracking noise of `sigma_px` per image coordinate on every current observation, and every fourth track
// moved by 2.2-2.8 px: just beyond the 2 px that makes flow wrong.
std::vector<bool> noisy_with_slight_disturbers(std::vector<Correspondence>& tracks, const StereoGeometry& g,
                                               double sigma_px, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, sigma_px);
  std::uniform_real_distribution<double> shift(2.2, 2.8);
  std::vector<bool> outlier(tracks.size(), false);
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const double du = k % 4 == 0 ? shift(rng) : 0;
    outlier[k] = du != 0;
    tracks[k].current.u_left += du + noise(rng);
    tracks[k].current.v += noise(rng);
    tracks[k].current.u_right += du + noise(rng);
    tracks[k].current_point = g.triangulate(tracks[k].current, 0);
  }
  return outlier;
}

TEST_F(GateTest, AroundTheConfirmedMotionTheGateFollowsTheNoiseTheTracksShow) {
  const MotionPrior prior = camera_prior(straight(0.3), test_vehicle_from_camera());
  // Precise tracks: the gate closes in and rejects flow that is only 2.2 px off.
  auto precise = static_scene(geometry, prior.camera_delta, 200, 8);
  const auto precise_outliers = noisy_with_slight_disturbers(precise, geometry, 0.15, 9);
  std::vector<TrackClass> verdicts(precise.size());
  gate.classify(precise, prior, geometry, verdicts);
  ASSERT_TRUE(gate.outcome().refined);
  Counts c = score(verdicts, precise_outliers);
  EXPECT_EQ(c.false_negative, 0);
  EXPECT_LE(c.false_positive, 2);
  // Noisy tracks: the gate opens instead of rejecting the static world's noise.
  auto noisy = static_scene(geometry, prior.camera_delta, 200, 8);
  const auto noisy_outliers = noisy_with_slight_disturbers(noisy, geometry, 0.6, 9);
  gate.classify(noisy, prior, geometry, verdicts);
  ASSERT_TRUE(gate.outcome().refined);
  c = score(verdicts, noisy_outliers);
  EXPECT_LE(c.false_positive, 8);  // of 150 static tracks
}

TEST_F(GateTest, WithoutTheRefinedPassTheGateGrowsWithTheOdometrysCovariance) {
  GateParams params;
  params.refine = false;
  OdometryGate coarse(params, OdometryParams{}, geometry);
  OdometryDelta odometry = straight(0.3);
  const OdometryUncertainty flat{.tilt_sigma_rad_per_m = 0, .vertical_sigma_m_per_m = 0};
  const MotionPrior prior = camera_prior(odometry, test_vehicle_from_camera(), flat);
  // The truth drove 0.3 m further than the odometry says.
  auto tracks =
      static_scene(geometry, camera_prior(straight(0.6), test_vehicle_from_camera()).camera_delta, 200, 7);
  std::vector<TrackClass> verdicts(tracks.size());
  coarse.classify(tracks, prior, geometry, verdicts);
  const int tight = coarse.outcome().consistent;
  odometry.covariance(0, 0) = 0.3 * 0.3;
  coarse.classify(tracks, camera_prior(odometry, test_vehicle_from_camera(), flat), geometry, verdicts);
  EXPECT_LT(tight, 200);
  EXPECT_EQ(coarse.outcome().consistent, 200);
}

TEST_F(GateTest, SpinningWheelsOnAStuckVehicleAreDetectedAndTheStepGoesVisionOnly) {
  // Scripted odometry: the wheels report 0.4 m forward, the camera did not move at all.
  const MotionPrior prior = camera_prior(straight(0.4), test_vehicle_from_camera());
  auto tracks = static_scene(geometry, Eigen::Isometry3d::Identity(), 200, 8);
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  EXPECT_FALSE(gate.prior_trusted());
  EXPECT_EQ(score(verdicts, std::vector<bool>(tracks.size(), false)).unclassified, 200);
  EXPECT_GE(gate.outcome().consensus_cells, GateParams{}.distrust_min_cells);
}

TEST_F(GateTest, RecoversOnTheNextFrameWhereOdometryAndVisionAgree) {
  const MotionPrior wrong = camera_prior(straight(0.4), test_vehicle_from_camera());
  auto still = static_scene(geometry, Eigen::Isometry3d::Identity(), 200, 9);
  std::vector<TrackClass> verdicts(still.size());
  gate.classify(still, wrong, geometry, verdicts);
  ASSERT_FALSE(gate.prior_trusted());
  const MotionPrior right = camera_prior(straight(0.3), test_vehicle_from_camera());
  auto moving = static_scene(geometry, right.camera_delta, 200, 10);
  gate.classify(moving, right, geometry, verdicts);
  EXPECT_TRUE(gate.prior_trusted());
  EXPECT_EQ(gate.outcome().consistent, 200);
}

TEST_F(GateTest, ALargeDisturberInOneCornerDoesNotMakeTheOdometryDistrusted) {
  // 70 % of the tracks lie on one rigid object in the image's top-left quarter; it moves on its own.
  const MotionPrior prior = camera_prior(straight(0.3), test_vehicle_from_camera());
  auto tracks = static_scene(geometry, prior.camera_delta, 60, 11);
  Eigen::Isometry3d object_motion = prior.camera_delta;
  object_motion.translation() += Eigen::Vector3d(0.4, 0, 0);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(20, 300), v(20, 220);
  std::vector<bool> outlier(tracks.size(), false);
  while (tracks.size() < 200) {
    const double depth = 8;
    const Eigen::Vector3d p((u(rng) - geometry.cx) * depth / geometry.fx,
                            (v(rng) - geometry.cy) * depth / geometry.fy, depth);
    tracks.push_back(observe(geometry, p, object_motion, static_cast<std::uint32_t>(tracks.size())));
    outlier.push_back(true);
  }
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  EXPECT_TRUE(gate.prior_trusted());
  const Counts c = score(verdicts, outlier);
  EXPECT_EQ(c.false_negative, 0);
  EXPECT_EQ(c.false_positive, 0);
}

TEST_F(GateTest, ADisturberInsideTheOdometrysSlackThatOutnumbersTheWorldIsStillRejected) {
  // Two thirds of the tracks lie on an object that tilts against the world. Its motion lies at a
  // Mahalanobis distance^2 of 8 from the odometry's: inside the coarse gate and the prior's chi^2 bound, and
  // the best supported motion; but far less probable under the prior than the world's.
  const MotionPrior prior = camera_prior(straight(0.3), test_vehicle_from_camera());
  auto tracks = static_scene(geometry, prior.camera_delta, 60, 13);
  Eigen::Matrix<double, 6, 1> tilt = Eigen::Matrix<double, 6, 1>::Zero();
  tilt(3) = 1;
  const double angle = std::sqrt(8 / tilt.dot(prior.covariance.ldlt().solve(tilt)));
  ASSERT_GT(geometry.fy * angle, 4);  // px of wrong flow
  Eigen::Isometry3d object_motion = prior.camera_delta;
  object_motion.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * object_motion.linear();
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(20, 620), v(20, 460), z(4, 8);
  std::vector<bool> outlier(tracks.size(), false);
  while (tracks.size() < 180) {
    const double depth = z(rng);
    const Eigen::Vector3d p((u(rng) - geometry.cx) * depth / geometry.fx,
                            (v(rng) - geometry.cy) * depth / geometry.fy, depth);
    const StereoObservation moved = geometry.project(object_motion * p, 0);
    if (moved.u_left < 0 || moved.u_left >= geometry.width || moved.v < 0 || moved.v >= geometry.height)
      continue;
    tracks.push_back(observe(geometry, p, object_motion, static_cast<std::uint32_t>(tracks.size())));
    outlier.push_back(true);
  }
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  EXPECT_TRUE(gate.prior_trusted());
  EXPECT_TRUE(gate.outcome().refined);
  const Counts c = score(verdicts, outlier);
  EXPECT_EQ(c.false_negative, 0);
  EXPECT_LE(c.false_positive, 3);
}

TEST_F(GateTest, APoseOutsideTheTrustedPriorsUncertaintyIsOverruledByTheConfirmedMotion) {
  const MotionPrior prior = camera_prior(straight(0.3), test_vehicle_from_camera());
  auto tracks = static_scene(geometry, prior.camera_delta, 200, 15);
  std::vector<TrackClass> verdicts(tracks.size());
  gate.classify(tracks, prior, geometry, verdicts);
  ASSERT_TRUE(gate.prior_trusted());
  EXPECT_FALSE(gate.overrule(&prior.camera_delta));
  Eigen::Isometry3d far = prior.camera_delta;
  far.translation() += Eigen::Vector3d(0.2, 0, 0);
  const auto replaced = gate.overrule(&far);
  ASSERT_TRUE(replaced);
  EXPECT_LT((replaced->translation() - prior.camera_delta.translation()).norm(), 0.01);
  ASSERT_TRUE(gate.overrule(nullptr));  // vision found no pose: the step is bridged

  // A distrusted prior never overrules vision.
  const MotionPrior wrong = camera_prior(straight(0.4), test_vehicle_from_camera());
  auto still = static_scene(geometry, Eigen::Isometry3d::Identity(), 200, 16);
  gate.classify(still, wrong, geometry, verdicts);
  ASSERT_FALSE(gate.prior_trusted());
  EXPECT_FALSE(gate.overrule(nullptr));
}

TEST_F(GateTest, TheOdometryOverrulesAPoseOnABunchedOrSlidingConsensusButNotOnWhatWrongWheelsExplain) {
  // Too few static tracks for pass 2 to confirm a motion; 52 tracks share another motion, far outside the
  // odometry's uncertainty, on which vision's pose rests.
  const MotionPrior prior = camera_prior(straight(0.3), test_vehicle_from_camera());
  const auto scene = [&](const Eigen::Isometry3d& motion, double u_max, double v_max, std::uint64_t seed) {
    auto tracks = static_scene(geometry, prior.camera_delta, 8, seed);
    std::mt19937_64 rng(seed + 1);
    std::uniform_real_distribution<double> u(20, u_max), v(20, v_max);
    while (tracks.size() < 60) {
      const double depth = 8;
      const double pv = v(rng);
      const double pu = u(rng);
      const Eigen::Vector3d p((pu - geometry.cx) * depth / geometry.fx,
                              (pv - geometry.cy) * depth / geometry.fy, depth);
      tracks.push_back(observe(geometry, p, motion, static_cast<std::uint32_t>(tracks.size())));
    }
    return tracks;
  };
  Eigen::Isometry3d sideways = prior.camera_delta;
  sideways.translation() += Eigen::Vector3d(0.4, 0, 0);
  std::vector<TrackClass> verdicts(60);
  const auto odometry_carries = [&](const Eigen::Isometry3d& estimated) {
    const auto replaced = gate.overrule(&estimated);
    return replaced && (replaced->translation() - prior.camera_delta.translation()).norm() < 1e-9;
  };

  // An object sliding sideways in the top-left quarter: a disturber, and the odometry carries the step.
  gate.classify(scene(sideways, 300, 220, 17), prior, geometry, verdicts);
  ASSERT_TRUE(gate.prior_trusted());
  ASSERT_FALSE(gate.outcome().refined);
  EXPECT_TRUE(gate.outcome().consensus_found);
  EXPECT_FALSE(gate.outcome().consensus_large);
  EXPECT_TRUE(odometry_carries(sideways));
  EXPECT_FALSE(gate.overrule(&prior.camera_delta));  // a pose inside the prior's uncertainty stays

  // Spread over the image, but sliding sideways: wheels cannot cause that, so it is a disturber still.
  gate.classify(scene(sideways, 620, 460, 19), prior, geometry, verdicts);
  ASSERT_TRUE(gate.prior_trusted());
  EXPECT_TRUE(gate.outcome().consensus_large);
  EXPECT_FALSE(gate.outcome().consensus_wheel_like);
  EXPECT_TRUE(odometry_carries(sideways));

  // Spread over the image and standing still: the wheels spin, and vision is right.
  const Eigen::Isometry3d stuck = Eigen::Isometry3d::Identity();
  gate.classify(scene(stuck, 620, 460, 21), prior, geometry, verdicts);
  EXPECT_TRUE(gate.outcome().consensus_wheel_like);
  EXPECT_FALSE(gate.prior_trusted());
  EXPECT_FALSE(gate.overrule(&stuck));
}

}  // namespace
