#include "vo/rigid_solver.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "synthetic.hpp"

namespace ravon::vo {
namespace {

std::vector<Eigen::Vector3d> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-10, 10);
  std::vector<Eigen::Vector3d> p;
  // One draw per statement: the order of evaluation of function arguments is unspecified (gcc and clang
  // differ), and the data must not depend on the compiler.
  for (int i = 0; i < n; ++i) {
    const double z = d(rng) + 15;
    const double y = d(rng);
    const double x = d(rng);
    p.emplace_back(x, y, z);
  }
  return p;
}

TEST(RigidSolver, RecoversAKnownTransformExactly) {
  const Eigen::Isometry3d truth = test::make_motion(7.0, -3.0, {0.4, -0.2, 1.3});
  for (int n : {3, 4, 50}) {
    const auto from = random_points(n, 1);
    std::vector<Eigen::Vector3d> to;
    for (const auto& p : from) to.push_back(truth * p);
    Eigen::Isometry3d estimate;
    ASSERT_TRUE(solve_rigid(from, to, {}, estimate)) << n;
    EXPECT_LT((estimate.matrix() - truth.matrix()).norm(), 1e-9) << n;
  }
}

TEST(RigidSolver, StaysWithinBoundsUnderNoise) {
  const Eigen::Isometry3d truth = test::make_motion(-4.0, 1.0, {0.1, 0.0, -0.8});
  const auto from = random_points(200, 2);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from) {
    const double nz = noise(rng);
    const double ny = noise(rng);
    const double nx = noise(rng);
    to.push_back(truth * p + Eigen::Vector3d(nx, ny, nz));
  }
  Eigen::Isometry3d estimate;
  ASSERT_TRUE(solve_rigid(from, to, {}, estimate));
  // 1 cm noise on 200 points spread over 20 m: the error is a few mm and a few hundredths of a degree.
  EXPECT_LT((estimate.translation() - truth.translation()).norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(estimate.linear() * truth.linear().transpose()).angle() * test::kDegPerRad,
            0.02);
}

TEST(RigidSolver, WeightsSelectThePointsThatCount) {
  const Eigen::Isometry3d truth = test::make_motion(2.0, 0.0, {0.0, 0.0, 1.0});
  auto from = random_points(20, 4);
  std::vector<Eigen::Vector3d> to;
  std::vector<double> weights;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const bool corrupted = i % 4 == 0;
    to.push_back(truth * from[i] + (corrupted ? Eigen::Vector3d(3, -2, 1) : Eigen::Vector3d::Zero()));
    weights.push_back(corrupted ? 0.0 : 1.0);
  }
  Eigen::Isometry3d estimate;
  ASSERT_TRUE(solve_rigid(from, to, weights, estimate));
  EXPECT_LT((estimate.matrix() - truth.matrix()).norm(), 1e-9);
}

TEST(RigidSolver, RefusesDegenerateInput) {
  Eigen::Isometry3d estimate;
  const std::vector<Eigen::Vector3d> two{{0, 0, 1}, {1, 0, 1}};
  EXPECT_FALSE(solve_rigid(two, two, {}, estimate));
  const std::vector<Eigen::Vector3d> line{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {3, 0, 1}};
  EXPECT_FALSE(solve_rigid(line, line, {}, estimate));
  const std::vector<Eigen::Vector3d> three{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  EXPECT_FALSE(solve_rigid(three, three, std::vector<double>{0, 0, 0}, estimate));
}

}  // namespace
}  // namespace ravon::vo
