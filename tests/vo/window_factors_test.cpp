#include "vo/window_factors.hpp"

#include <gtest/gtest.h>

#include <random>

#include "synthetic.hpp"
#include "vo/window_pose.hpp"

namespace ravon::vo {
namespace {

constexpr double kStep = 1e-6;

Eigen::Isometry3d pose_at(double yaw_deg, double pitch_deg, const Eigen::Vector3d& t) {
  return test::make_motion(yaw_deg, pitch_deg, t);
}

// Numeric Jacobian of `cost` in the tangent space of each parameter block: PoseManifold::Plus for the
// 7-dimensional ones, plain addition for the scalars.
template <int kResiduals>
Eigen::MatrixXd numeric_jacobian(const ceres::CostFunction& cost, std::vector<std::vector<double>> blocks,
                                 std::size_t block) {
  const PoseManifold manifold;
  const int tangent = blocks[block].size() == 7 ? 6 : static_cast<int>(blocks[block].size());
  Eigen::MatrixXd j(kResiduals, tangent);
  for (int c = 0; c < tangent; ++c) {
    double r[2][kResiduals];
    for (int side = 0; side < 2; ++side) {
      std::vector<std::vector<double>> moved = blocks;
      const double h = side == 0 ? kStep : -kStep;
      if (tangent == 6) {
        double delta[6] = {0, 0, 0, 0, 0, 0};
        delta[c] = h;
        manifold.Plus(blocks[block].data(), delta, moved[block].data());
      } else {
        moved[block][static_cast<std::size_t>(c)] += h;
      }
      std::vector<const double*> parameters;
      for (const auto& b : moved) parameters.push_back(b.data());
      EXPECT_TRUE(cost.Evaluate(parameters.data(), r[side], nullptr));
    }
    for (int i = 0; i < kResiduals; ++i) j(i, c) = (r[0][i] - r[1][i]) / (2 * kStep);
  }
  return j;
}

template <int kResiduals>
void expect_jacobians_match(const ceres::CostFunction& cost, const std::vector<std::vector<double>>& blocks) {
  std::vector<const double*> parameters;
  std::vector<std::vector<double>> analytic;
  std::vector<double*> jacobians;
  for (const auto& b : blocks) {
    parameters.push_back(b.data());
    analytic.emplace_back(kResiduals * b.size());
  }
  for (auto& a : analytic) jacobians.push_back(a.data());
  double residuals[kResiduals];
  ASSERT_TRUE(cost.Evaluate(parameters.data(), residuals, jacobians.data()));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const int ambient = static_cast<int>(blocks[b].size());
    const Eigen::MatrixXd numeric = numeric_jacobian<kResiduals>(cost, blocks, b);
    for (int i = 0; i < kResiduals; ++i) {
      for (int c = 0; c < numeric.cols(); ++c) {
        const double a = analytic[b][static_cast<std::size_t>(i * ambient + c)];
        EXPECT_NEAR(a, numeric(i, c), 1e-4 * std::max(1.0, std::abs(numeric(i, c))))
            << "block " << b << " residual " << i << " column " << c;
      }
      if (ambient == 7) {
        EXPECT_EQ(analytic[b][static_cast<std::size_t>(i * 7 + 6)], 0.0);
      }
    }
  }
}

std::vector<double> as_block(const Eigen::Isometry3d& pose) {
  const WindowPose p = to_window_pose(pose);
  return {p.begin(), p.end()};
}

class WindowFactorTest : public ::testing::Test {
 protected:
  StereoGeometry geometry_ = test::geometry_of(test::rectified_calibration());
  WindowCamera camera_ = WindowCamera::from(geometry_, 0.2, 0.5);
  Eigen::Isometry3d anchor_ = pose_at(3, -2, {0.4, -0.1, 1.5});
  Eigen::Isometry3d frame_ = pose_at(-5, 1, {0.9, 0.05, 2.7});
  Eigen::Vector3d world_point_ = Eigen::Vector3d(2.0, 0.5, 14.0);
};

TEST_F(WindowFactorTest, StereoReprojectionIsZeroAtTheTruthAndItsJacobiansMatchNumericOnes) {
  const Eigen::Vector3d in_anchor = anchor_.inverse() * world_point_;
  const std::vector<double> landmark = {in_anchor.x() / in_anchor.z(), in_anchor.y() / in_anchor.z(),
                                        1.0 / in_anchor.z()};
  const StereoObservation seen = geometry_.project(frame_.inverse() * world_point_, 0.2);
  StereoReprojectionFactor factor;
  factor.set(camera_, seen);
  const std::vector<std::vector<double>> truth = {as_block(anchor_), as_block(frame_), landmark};
  double residuals[3];
  std::vector<const double*> parameters = {truth[0].data(), truth[1].data(), truth[2].data()};
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  for (double r : residuals) EXPECT_NEAR(r, 0.0, 1e-9);
  // Away from the truth too, where the Jacobians are not those of a zero residual.
  const std::vector<std::vector<double>> off = {as_block(pose_at(4, -1, {0.5, -0.2, 1.4})),
                                                as_block(pose_at(-6, 2, {0.8, 0.1, 2.9})),
                                                {landmark[0] + 0.01, landmark[1] - 0.02, 1.1 * landmark[2]}};
  expect_jacobians_match<3>(factor, off);
}

TEST_F(WindowFactorTest, AStereoReprojectionBehindTheCameraIsRefused) {
  StereoReprojectionFactor factor;
  factor.set(camera_, {320, 120, 310});
  const std::vector<double> a = as_block(Eigen::Isometry3d::Identity());
  const std::vector<double> behind = as_block(pose_at(180, 0, {0, 0, 0}));
  const double landmark[3] = {0, 0, 0.1};
  const double* parameters[3] = {a.data(), behind.data(), landmark};
  double residuals[3];
  EXPECT_FALSE(factor.Evaluate(parameters, residuals, nullptr));
}

TEST_F(WindowFactorTest, AnchorReprojectionIsZeroAtTheObservedLandmarkAndItsJacobianMatches) {
  const StereoObservation seen = geometry_.project({1.0, 0.5, 12.0}, 0.2);
  const Eigen::Vector3d landmark = anchored_landmark(camera_, seen);
  EXPECT_NEAR(landmark.x(), 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(landmark.y(), 0.5 / 12.0, 1e-12);
  EXPECT_NEAR(landmark.z(), 1.0 / 12.0, 1e-12);
  AnchorReprojectionFactor factor;
  factor.set(camera_, seen);
  const double* parameters[1] = {landmark.data()};
  double residuals[3];
  ASSERT_TRUE(factor.Evaluate(parameters, residuals, nullptr));
  for (double r : residuals) EXPECT_NEAR(r, 0.0, 1e-9);
  expect_jacobians_match<3>(factor, {{0.1, -0.05, 1.0 / 9.0}});
}

TEST_F(WindowFactorTest, WheelOdometryIsZeroForTheMeasuredMotionAndItsJacobiansMatch) {
  // A camera looking forward (+z) on a vehicle whose x is forward and z up, 1.6 m above the axle.
  Eigen::Isometry3d vehicle_from_camera = Eigen::Isometry3d::Identity();
  vehicle_from_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  vehicle_from_camera.translation() = Eigen::Vector3d(0.8, 0.1, 1.6);
  Eigen::Isometry3d vehicle_delta = Eigen::Isometry3d::Identity();
  vehicle_delta.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  vehicle_delta.translation() = Eigen::Vector3d(1.2, 0.03, 0);
  Matrix6d covariance = Matrix6d::Identity() * 1e-4;
  covariance(0, 0) = 4e-4;
  WheelOdometryFactor factor;
  factor.set(vehicle_from_camera, vehicle_from_camera, vehicle_delta, covariance, 1.0);
  // camera_j = camera_i * (V^-1 delta V): the camera poses that the vehicle delta gives.
  const Eigen::Isometry3d later =
      anchor_ * (vehicle_from_camera.inverse() * vehicle_delta * vehicle_from_camera);
  const std::vector<std::vector<double>> truth = {as_block(anchor_), as_block(later)};
  double residuals[6];
  std::vector<const double*> parameters = {truth[0].data(), truth[1].data()};
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  for (double r : residuals) EXPECT_NEAR(r, 0.0, 1e-9);
  expect_jacobians_match<6>(factor, {as_block(anchor_), as_block(frame_)});
  // 2 cm further forward than measured (in the vehicle at the later frame) is one sigma of the forward
  // distance: a whitened residual of 1.
  const Eigen::Isometry3d further = vehicle_delta * Eigen::Translation3d(0.02, 0, 0);
  const std::vector<double> moved =
      as_block(anchor_ * (vehicle_from_camera.inverse() * further * vehicle_from_camera));
  parameters[1] = moved.data();
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  EXPECT_NEAR(residuals[0], 1.0, 1e-6);
  // Half the weight: the whitened residual shrinks by sqrt(2).
  factor.set(vehicle_from_camera, vehicle_from_camera, vehicle_delta, covariance, 0.5);
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  EXPECT_NEAR(residuals[0], std::sqrt(0.5), 1e-6);
}

TEST_F(WindowFactorTest, WheelOdometryTakesEachFramesExtrinsicsOfAMovingHead) {
  // The head pans 20 degrees left about the vehicle's z between the frames while the vehicle drives 1 m.
  Eigen::Isometry3d earlier = Eigen::Isometry3d::Identity();
  earlier.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  earlier.translation() = Eigen::Vector3d(0.8, 0.1, 1.6);
  Eigen::Isometry3d pan = Eigen::Isometry3d::Identity();
  pan.linear() = Eigen::AngleAxisd(20 / test::kDegPerRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d later = pan * earlier;
  const Eigen::Isometry3d vehicle_delta(Eigen::Translation3d(1.0, 0, 0));
  const Matrix6d covariance = Matrix6d::Identity() * 1e-4;
  // The camera poses that the vehicle delta and the two heads give: camera_j = camera_i * (Vi^-1 delta Vj).
  const Eigen::Isometry3d camera_later = anchor_ * (earlier.inverse() * vehicle_delta * later);
  const std::vector<std::vector<double>> truth = {as_block(anchor_), as_block(camera_later)};
  const std::vector<const double*> parameters = {truth[0].data(), truth[1].data()};
  double residuals[6];
  WheelOdometryFactor factor;
  factor.set(earlier, later, vehicle_delta, covariance, 1.0);
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  for (double r : residuals) EXPECT_NEAR(r, 0.0, 1e-9);
  expect_jacobians_match<6>(factor, {as_block(anchor_), as_block(frame_)});
  // The same camera poses read through one fixed extrinsic: the head's turn looks like the vehicle's yaw.
  factor.set(earlier, earlier, vehicle_delta, covariance, 1.0);
  ASSERT_TRUE(factor.Evaluate(parameters.data(), residuals, nullptr));
  EXPECT_NEAR(std::abs(residuals[5]) * 1e-2, 20 / test::kDegPerRad, 1e-3);
}

TEST(PoseManifoldTest, PlusThenMinusGivesTheStepBack) {
  const PoseManifold manifold;
  const WindowPose x = to_window_pose(test::make_motion(10, 5, {1, 2, 3}));
  const double delta[6] = {0.1, -0.2, 0.3, 0.01, -0.02, 0.03};
  WindowPose y{};
  ASSERT_TRUE(manifold.Plus(x.data(), delta, y.data()));
  double back[6];
  ASSERT_TRUE(manifold.Minus(y.data(), x.data(), back));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(back[i], delta[i], 1e-12);
  Vector6d step;
  step << 0.1, -0.2, 0.3, 0.01, -0.02, 0.03;
  EXPECT_TRUE(plus(to_isometry(x), step).isApprox(to_isometry(y), 1e-12));
}

}  // namespace
}  // namespace ravon::vo
