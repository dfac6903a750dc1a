// The renderer's projection is exact pinhole: markers at known 3D points land where K [R|t] says, and a
// stereo pair shows disparity f * b / Z.
#include "renderer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "primitives.hpp"
#include "textures.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kAtlasSize = 256;

Texture flat_texture(int size, std::uint8_t value) {
  return {size,
          std::vector<std::uint8_t>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), value)};
}

// Small cubes (each its own object id) at given world points, seen by cameras in an otherwise empty world.
// Each is sized to appear about 6 px wide from the camera at `eye`.
double half_size(const Eigen::Vector3d& point, const Eigen::Vector3d& eye);

SceneMeshes marker_scene(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& eye) {
  SceneMeshes scene;
  scene.terrain_texture = flat_texture(64, 0);
  scene.atlas = make_atlas(1, kAtlasSize);
  const Material white{tile_rect(AtlasTile::kMarker, kAtlasSize), 1.0f};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(half_size(points[i], eye));
    scene.moving.push_back({make_box(-h, h, white), static_cast<std::uint8_t>(i + 1)});
  }
  return scene;
}

double half_size(const Eigen::Vector3d& point, const Eigen::Vector3d& eye) {
  return 0.012 * (point - eye).norm();
}

std::vector<Eigen::Isometry3d> poses_at(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Vector3d& p : points) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = p;
    poses.push_back(pose);
  }
  return poses;
}

Eigen::Vector2d centroid(const std::vector<std::uint8_t>& ids, std::uint8_t id) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u)
      if (ids[static_cast<std::size_t>(v * kWidth + u)] == id) {
        sum += Eigen::Vector2d(u, v);
        ++count;
      }
  EXPECT_GT(count, 20) << "marker " << int{id} << " barely visible";
  return sum / std::max(count, 1);
}

PinholeView camera(const Eigen::Isometry3d& world_from_camera) {
  return {kWidth, kHeight, 260.0, 255.0, 171.3, 113.8, world_from_camera.inverse()};
}

Eigen::Vector2d project(const PinholeView& view, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = view.camera_from_world * world;
  return {view.fx * c.x() / c.z() + view.cx, view.fy * c.y() / c.z() + view.cy};
}

Eigen::Isometry3d tilted_camera() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.4, -0.3, 0.2);
  return pose;
}

TEST(SimRenderer, MarkersLandWhereThePinholeProjectionSays) {
  // Points spread over the image (including near the corners) at 3..12 m.
  const Eigen::Isometry3d world_from_camera = tilted_camera();
  const PinholeView view = camera(world_from_camera);
  std::vector<Eigen::Vector3d> points;
  const std::vector<Eigen::Vector3d> in_camera{{-1.5, -1.0, 3.0}, {1.7, 1.1, 3.5},   {0.0, 0.0, 6.0},
                                               {-4.0, 3.0, 12.0}, {5.0, -3.6, 11.0}, {0.3, 0.4, 4.0}};
  for (const Eigen::Vector3d& c : in_camera) points.push_back(world_from_camera * c);
  auto renderer = Renderer::create(marker_scene(points, world_from_camera.translation()), kWidth, kHeight);
  ASSERT_TRUE(renderer) << renderer.error().message;
  std::vector<std::uint8_t> ids(kWidth * kHeight);
  std::vector<float> depth(kWidth * kHeight);
  const auto poses = poses_at(points);
  ASSERT_TRUE((*renderer)->render(view, poses, {nullptr, ids.data(), depth.data()}));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d expected = project(view, points[i]);
    const Eigen::Vector2d measured = centroid(ids, static_cast<std::uint8_t>(i + 1));
    EXPECT_LT((measured - expected).norm(), 0.5)
        << "marker " << i << " expected " << expected.transpose() << " measured " << measured.transpose();
    // The depth buffer holds the metric Z of the cube's near surface, less than sqrt(3) half sizes in front.
    const int u = static_cast<int>(std::lround(expected.x()));
    const int v = static_cast<int>(std::lround(expected.y()));
    const double z = (view.camera_from_world * points[i]).z();
    const double h = half_size(points[i], world_from_camera.translation());
    EXPECT_LT(depth[static_cast<std::size_t>(v * kWidth + u)], z) << "marker " << i;
    EXPECT_GT(depth[static_cast<std::size_t>(v * kWidth + u)], z - 1.75 * h) << "marker " << i;
  }
}

TEST(SimRenderer, StereoDisparityIsFocalTimesBaselineOverDepth) {
  const double baseline = 0.35;
  const Eigen::Isometry3d world_from_left = tilted_camera();
  Eigen::Isometry3d left_from_right = Eigen::Isometry3d::Identity();
  left_from_right.translation() = Eigen::Vector3d(baseline, 0, 0);
  const PinholeView left = camera(world_from_left);
  const PinholeView right = camera(world_from_left * left_from_right);
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& c :
       std::vector<Eigen::Vector3d>{{-0.5, 0.2, 2.5}, {0.4, -0.3, 5.0}, {1.0, 0.8, 9.0}, {-2.0, -1.0, 15.0}})
    points.push_back(world_from_left * c);
  auto renderer = Renderer::create(marker_scene(points, world_from_left.translation()), kWidth, kHeight);
  ASSERT_TRUE(renderer) << renderer.error().message;
  std::vector<std::uint8_t> left_ids(kWidth * kHeight), right_ids(kWidth * kHeight);
  const auto poses = poses_at(points);
  ASSERT_TRUE((*renderer)->render(left, poses, {nullptr, left_ids.data(), nullptr}));
  ASSERT_TRUE((*renderer)->render(right, poses, {nullptr, right_ids.data(), nullptr}));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto id = static_cast<std::uint8_t>(i + 1);
    const Eigen::Vector2d l = centroid(left_ids, id);
    const Eigen::Vector2d r = centroid(right_ids, id);
    const double z = (left.camera_from_world * points[i]).z();
    EXPECT_NEAR(l.x() - r.x(), left.fx * baseline / z, 0.5) << "marker " << i;
    EXPECT_NEAR(l.y(), r.y(), 0.5) << "rectified rows, marker " << i;
  }
}

}  // namespace
}  // namespace ravon::mocks::sim
