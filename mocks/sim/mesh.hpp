#pragma once
// Triangle meshes as the renderer takes them: positions in metres in the mesh's own frame (the world for
// static scenery), a texture coordinate into the mesh's texture and a baked shading factor.
#include <cstdint>
#include <vector>

namespace ravon::mocks::sim {

struct Vertex {
  float x = 0, y = 0, z = 0;
  float u = 0, v = 0;
  float shade = 1;
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;

  void append(const Mesh& other) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (std::uint32_t index : other.indices) indices.push_back(base + index);
  }
};

// An 8-bit grey texture, row-major, square, with power-of-two size.
struct Texture {
  int size = 0;
  std::vector<std::uint8_t> texels;
};

}  // namespace ravon::mocks::sim
