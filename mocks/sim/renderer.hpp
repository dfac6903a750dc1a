#pragma once
// Rasterises the scene for one pinhole view with OpenGL (Mesa llvmpipe, headless). Exact pinhole projection
// (OpenCV pixel-centre convention), reverse-Z with a 32-bit float depth buffer, and an object-id target.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>

#include "gl_context.hpp"
#include "hal/result.hpp"
#include "mesh.hpp"

namespace ravon::mocks::sim {

struct PinholeView {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();
};

struct MovingMesh {
  Mesh mesh;            // in the object's own frame
  std::uint8_t id = 0;  // written into the object-id image
};

struct SceneMeshes {
  Mesh terrain;  // world frame, id 0; texture coordinates index the terrain texture (repeating)
  Mesh scenery;  // world frame; texture coordinates index the atlas
  std::vector<MovingMesh> moving;
  Texture terrain_texture;
  Texture atlas;
};

// Where the readback goes; a null pointer skips that image. Buffers are width*height, row 0 at the top.
struct RenderTargets {
  std::uint8_t* grey = nullptr;
  std::uint8_t* object_id = nullptr;
  float* depth_m = nullptr;  // metric Z in the camera frame; +infinity where nothing was hit (sky)
};

class Renderer {
 public:
  static constexpr double kNearPlaneM = 0.05;
  static constexpr std::uint8_t kSkyGrey = 190;

  static hal::Result<std::unique_ptr<Renderer>> create(const SceneMeshes& scene, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // `world_from_moving` holds one pose per moving mesh, in the order they were given.
  hal::Status render(const PinholeView& view, std::span<const Eigen::Isometry3d> world_from_moving,
                     const RenderTargets& targets);

 private:
  struct Gl;
  Renderer(std::unique_ptr<GlContext> context, int width, int height);
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Gl> gl_;
  int width_;
  int height_;
};

}  // namespace ravon::mocks::sim
