#include "primitives.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace ravon::mocks::sim {
namespace {

Vertex vertex(const Eigen::Vector3d& p, float u, float v, float shade) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), u, v, shade};
}

float lerp(float a, float b, double t) {
  return a + (b - a) * static_cast<float>(t);
}

}  // namespace

Mesh placed(Mesh mesh, const Eigen::Isometry3d& pose) {
  for (Vertex& v : mesh.vertices) {
    const Eigen::Vector3d p = pose * Eigen::Vector3f(v.x, v.y, v.z).cast<double>();
    v.x = static_cast<float>(p.x());
    v.y = static_cast<float>(p.y());
    v.z = static_cast<float>(p.z());
  }
  return mesh;
}

float sun_shade(const Eigen::Vector3d& normal) {
  static const Eigen::Vector3d sun = Eigen::Vector3d(0.4, 0.3, 0.87).normalized();
  return static_cast<float>(0.5 + 0.5 * std::max(0.0, normal.normalized().dot(sun)));
}

Mesh make_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high, const Material& material) {
  Mesh mesh;
  const Eigen::Vector3d size = high - low;
  // Each face: its normal and two in-face axes; texture coordinates span the tile per face.
  const std::array<std::pair<int, double>, 6> faces{{{0, -1}, {0, 1}, {1, -1}, {1, 1}, {2, -1}, {2, 1}}};
  for (const auto& [axis, sign] : faces) {
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normal[axis] = sign;
    const float shade = sun_shade(normal) * material.brightness;
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int corner = 0; corner < 4; ++corner) {
      const double s = (corner == 1 || corner == 2) ? 1.0 : 0.0;
      const double t = corner >= 2 ? 1.0 : 0.0;
      Eigen::Vector3d p = low;
      p[axis] = sign > 0 ? high[axis] : low[axis];
      p[a] = low[a] + s * size[a];
      p[b] = low[b] + t * size[b];
      mesh.vertices.push_back(vertex(p, lerp(material.tile.u0, material.tile.u1, s),
                                     lerp(material.tile.v0, material.tile.v1, t), shade));
    }
    for (std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + index);
  }
  return mesh;
}

Mesh make_blob(const Eigen::Vector3d& radii, double lumpiness, const Material& material, Rng& rng) {
  constexpr int kRings = 10;
  constexpr int kSegments = 16;
  // Lumps: a few random directions pushing the surface out or in.
  std::array<std::pair<Eigen::Vector3d, double>, 6> lumps;
  for (auto& [direction, strength] : lumps) {
    for (int axis = 0; axis < 3; ++axis) direction[axis] = rng.normal(1);
    direction.normalize();
    strength = rng.uniform(-lumpiness, lumpiness);
  }
  Mesh mesh;
  for (int ring = 0; ring <= kRings; ++ring) {
    const double theta = std::numbers::pi * ring / kRings;
    for (int segment = 0; segment <= kSegments; ++segment) {
      const double phi = 2 * std::numbers::pi * segment / kSegments;
      const Eigen::Vector3d direction(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                      std::cos(theta));
      double scale = 1.0;
      for (const auto& [lump, strength] : lumps)
        scale += strength * std::pow(std::max(0.0, direction.dot(lump)), 3);
      const Eigen::Vector3d p = scale * direction.cwiseProduct(radii);
      const Eigen::Vector3d normal = direction.cwiseQuotient(radii);
      const double s = static_cast<double>(segment) / kSegments;
      const double t = static_cast<double>(ring) / kRings;
      mesh.vertices.push_back(vertex(p, lerp(material.tile.u0, material.tile.u1, s),
                                     lerp(material.tile.v0, material.tile.v1, t),
                                     sun_shade(normal) * material.brightness));
    }
  }
  for (int ring = 0; ring < kRings; ++ring) {
    for (int segment = 0; segment < kSegments; ++segment) {
      const auto i0 = static_cast<std::uint32_t>(ring * (kSegments + 1) + segment);
      const auto i1 = i0 + static_cast<std::uint32_t>(kSegments + 1);
      for (std::uint32_t index : {i0, i1, i0 + 1, i0 + 1, i1, i1 + 1}) mesh.indices.push_back(index);
    }
  }
  return mesh;
}

Mesh make_cylinder(double radius, double height, const Material& material) {
  constexpr int kSegments = 10;
  Mesh mesh;
  for (int segment = 0; segment <= kSegments; ++segment) {
    const double phi = 2 * std::numbers::pi * segment / kSegments;
    const Eigen::Vector3d normal(std::cos(phi), std::sin(phi), 0);
    const float u = lerp(material.tile.u0, material.tile.u1, static_cast<double>(segment) / kSegments);
    const float shade = sun_shade(normal) * material.brightness;
    mesh.vertices.push_back(vertex(radius * normal, u, material.tile.v1, shade));
    mesh.vertices.push_back(
        vertex(radius * normal + Eigen::Vector3d(0, 0, height), u, material.tile.v0, shade));
  }
  for (int segment = 0; segment < kSegments; ++segment) {
    const auto i = static_cast<std::uint32_t>(2 * segment);
    for (std::uint32_t index : {i, i + 2, i + 1, i + 1, i + 2, i + 3}) mesh.indices.push_back(index);
  }
  return mesh;
}

Mesh make_tuft(double width, double height, const Material& material, Rng& rng) {
  Mesh mesh;
  constexpr int kQuads = 5;
  for (int quad = 0; quad < kQuads; ++quad) {
    const double angle = std::numbers::pi * quad / kQuads + rng.uniform(-0.2, 0.2);
    const Eigen::Vector3d half(0.5 * width * std::cos(angle), 0.5 * width * std::sin(angle), 0);
    const Eigen::Vector3d up(0, 0, height * rng.uniform(0.7, 1.0));
    const float shade = material.brightness * static_cast<float>(rng.uniform(0.75, 1.0));
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(vertex(-half, material.tile.u0, material.tile.v1, shade));
    mesh.vertices.push_back(vertex(half, material.tile.u1, material.tile.v1, shade));
    mesh.vertices.push_back(vertex(half + up, material.tile.u1, material.tile.v0, shade));
    mesh.vertices.push_back(vertex(-half + up, material.tile.u0, material.tile.v0, shade));
    for (std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + index);
  }
  return mesh;
}

}  // namespace ravon::mocks::sim
