#include "renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ravon::mocks::sim {
namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
layout(location = 2) in float shade;
uniform mat4 clip_from_model;
out vec2 v_texcoord;
out float v_shade;
void main() {
  v_texcoord = texcoord;
  v_shade = shade;
  gl_Position = clip_from_model * vec4(position, 1.0);
}
)";

constexpr const char* kObjectFragmentShader = R"(#version 330 core
in vec2 v_texcoord;
in float v_shade;
uniform sampler2D surface;
uniform uint id;
layout(location = 0) out float grey;
layout(location = 1) out uint object_id;
void main() {
  grey = clamp(texture(surface, v_texcoord).r * v_shade, 0.0, 1.0);
  object_id = id;
}
)";

hal::Error gl_error(const std::string& what) {
  return hal::Error{hal::ErrorCode::kIo, "sim renderer: " + what};
}

hal::Result<GLuint> compile(GLenum type, const char* source) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_FALSE) {
    std::array<char, 2048> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    return tl::unexpected(gl_error(std::string("shader compile failed: ") + log.data()));
  }
  return shader;
}

hal::Result<GLuint> link(const char* fragment_source) {
  auto vertex = compile(GL_VERTEX_SHADER, kVertexShader);
  if (!vertex) return tl::unexpected(vertex.error());
  auto fragment = compile(GL_FRAGMENT_SHADER, fragment_source);
  if (!fragment) return tl::unexpected(fragment.error());
  GLuint program = glCreateProgram();
  glAttachShader(program, *vertex);
  glAttachShader(program, *fragment);
  glLinkProgram(program);
  glDeleteShader(*vertex);
  glDeleteShader(*fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_FALSE) {
    std::array<char, 2048> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    return tl::unexpected(gl_error(std::string("shader link failed: ") + log.data()));
  }
  return program;
}

GLuint upload_texture(const Texture& texture) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, texture.size, texture.size, 0, GL_RED, GL_UNSIGNED_BYTE,
               texture.texels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  // Trilinear, never anisotropic: any anisotropy level makes llvmpipe two orders of magnitude slower.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return id;
}

struct MeshBuffers {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
};

MeshBuffers upload_mesh(const Mesh& mesh) {
  MeshBuffers buffers;
  glGenVertexArrays(1, &buffers.vao);
  glBindVertexArray(buffers.vao);
  glGenBuffers(1, &buffers.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, buffers.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &buffers.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, shade)));
  glBindVertexArray(0);
  buffers.index_count = static_cast<GLsizei>(mesh.indices.size());
  return buffers;
}

void delete_mesh(const MeshBuffers& buffers) {
  glDeleteBuffers(1, &buffers.vbo);
  glDeleteBuffers(1, &buffers.ebo);
  glDeleteVertexArrays(1, &buffers.vao);
}

// Pinhole intrinsics as a GL clip matrix for camera coordinates (x right, y down, z forward). Window x equals
// u + 0.5 (GL samples pixel centres at half-integers, OpenCV puts them at integers); window y counts rows
// downwards, so row 0 of glReadPixels is the top image row. Reverse-Z with an infinite far plane: the depth
// buffer holds near / Z.
Eigen::Matrix4d clip_from_camera(const PinholeView& view) {
  Eigen::Matrix4d clip = Eigen::Matrix4d::Zero();
  clip(0, 0) = 2.0 * view.fx / view.width;
  clip(0, 2) = 2.0 * (view.cx + 0.5) / view.width - 1.0;
  clip(1, 1) = 2.0 * view.fy / view.height;
  clip(1, 2) = 2.0 * (view.cy + 0.5) / view.height - 1.0;
  clip(2, 3) = Renderer::kNearPlaneM;
  clip(3, 2) = 1.0;
  return clip;
}

void set_matrix(GLint location, const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix4f single = matrix.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, single.data());  // Eigen is column-major, as GL expects
}

}  // namespace

struct Renderer::Gl {
  GLuint object_program = 0;
  GLint object_matrix = -1, object_id = -1;
  GLuint terrain_texture = 0, atlas = 0;
  MeshBuffers terrain, scenery;
  std::vector<MeshBuffers> moving;
  std::vector<std::uint8_t> moving_ids;
  GLuint framebuffer = 0;
  std::array<GLuint, 3> renderbuffers{};
};

Renderer::Renderer(std::unique_ptr<GlContext> context, int width, int height)
    : context_(std::move(context)), gl_(std::make_unique<Gl>()), width_(width), height_(height) {}

hal::Result<std::unique_ptr<Renderer>> Renderer::create(const SceneMeshes& scene, int width, int height) {
  auto context = GlContext::create();
  if (!context) return tl::unexpected(context.error());
  std::unique_ptr<Renderer> renderer(new Renderer(std::move(*context), width, height));
  GlContext::Current current(*renderer->context_);
  if (!current.ok()) return tl::unexpected(gl_error("eglMakeCurrent failed"));
  Gl& gl = *renderer->gl_;

  auto object_program = link(kObjectFragmentShader);
  if (!object_program) return tl::unexpected(object_program.error());
  gl.object_program = *object_program;
  gl.object_matrix = glGetUniformLocation(gl.object_program, "clip_from_model");
  gl.object_id = glGetUniformLocation(gl.object_program, "id");

  gl.terrain_texture = upload_texture(scene.terrain_texture);
  gl.atlas = upload_texture(scene.atlas);
  gl.terrain = upload_mesh(scene.terrain);
  gl.scenery = upload_mesh(scene.scenery);
  for (const MovingMesh& moving : scene.moving) {
    gl.moving.push_back(upload_mesh(moving.mesh));
    gl.moving_ids.push_back(moving.id);
  }

  glGenFramebuffers(1, &gl.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.framebuffer);
  glGenRenderbuffers(3, gl.renderbuffers.data());
  const std::array<GLenum, 3> formats{GL_R8, GL_R8UI, GL_DEPTH_COMPONENT32F};
  const std::array<GLenum, 3> attachments{GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
  for (std::size_t i = 0; i < 3; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, gl.renderbuffers[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, gl.renderbuffers[i]);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return tl::unexpected(gl_error("framebuffer incomplete"));
  const std::array<GLenum, 2> draw_buffers{GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers.data());

  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDisable(GL_CULL_FACE);
  glViewport(0, 0, width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return tl::unexpected(gl_error("OpenGL setup failed with error " + std::to_string(error)));
  return renderer;
}

Renderer::~Renderer() {
  GlContext::Current current(*context_);
  if (!current.ok()) return;
  Gl& gl = *gl_;
  delete_mesh(gl.terrain);
  delete_mesh(gl.scenery);
  for (const MeshBuffers& moving : gl.moving) delete_mesh(moving);
  glDeleteFramebuffers(1, &gl.framebuffer);
  glDeleteRenderbuffers(3, gl.renderbuffers.data());
  const std::array<GLuint, 2> textures{gl.terrain_texture, gl.atlas};
  glDeleteTextures(2, textures.data());
  glDeleteProgram(gl.object_program);
}

hal::Status Renderer::render(const PinholeView& view, std::span<const Eigen::Isometry3d> world_from_moving,
                             const RenderTargets& targets) {
  if (view.width != width_ || view.height != height_)
    return hal::make_error(hal::ErrorCode::kConfig, "sim renderer: view size differs from the canvas");
  if (world_from_moving.size() != gl_->moving.size())
    return hal::make_error(hal::ErrorCode::kConfig, "sim renderer: one pose per moving object is needed");
  GlContext::Current current(*context_);
  if (!current.ok()) return hal::make_error(hal::ErrorCode::kIo, "sim renderer: eglMakeCurrent failed");
  Gl& gl = *gl_;

  glBindFramebuffer(GL_FRAMEBUFFER, gl.framebuffer);
  const std::array<GLfloat, 4> sky{kSkyGrey / 255.0f, 0, 0, 0};
  const std::array<GLuint, 4> no_object{0, 0, 0, 0};
  const GLfloat farthest = 0.0f;
  glClearBufferfv(GL_COLOR, 0, sky.data());
  glClearBufferuiv(GL_COLOR, 1, no_object.data());
  glClearBufferfv(GL_DEPTH, 0, &farthest);

  const Eigen::Matrix4d clip_from_world = clip_from_camera(view) * view.camera_from_world.matrix();
  // Roughly front to back (disturbers, scenery, then the ground), so the early depth test skips hidden
  // ground.
  glActiveTexture(GL_TEXTURE0);
  glUseProgram(gl.object_program);
  glBindTexture(GL_TEXTURE_2D, gl.atlas);
  for (std::size_t i = 0; i < gl.moving.size(); ++i) {
    set_matrix(gl.object_matrix, clip_from_world * world_from_moving[i].matrix());
    glUniform1ui(gl.object_id, gl.moving_ids[i]);
    glBindVertexArray(gl.moving[i].vao);
    glDrawElements(GL_TRIANGLES, gl.moving[i].index_count, GL_UNSIGNED_INT, nullptr);
  }
  set_matrix(gl.object_matrix, clip_from_world);
  glUniform1ui(gl.object_id, 0);
  glBindVertexArray(gl.scenery.vao);
  glDrawElements(GL_TRIANGLES, gl.scenery.index_count, GL_UNSIGNED_INT, nullptr);

  glBindTexture(GL_TEXTURE_2D, gl.terrain_texture);
  glBindVertexArray(gl.terrain.vao);
  glDrawElements(GL_TRIANGLES, gl.terrain.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);

  if (targets.grey != nullptr) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_UNSIGNED_BYTE, targets.grey);
  }
  if (targets.object_id != nullptr) {
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_UNSIGNED_BYTE, targets.object_id);
  }
  if (targets.depth_m != nullptr) {
    glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, targets.depth_m);
    const std::size_t count = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    for (std::size_t i = 0; i < count; ++i) {
      const float stored = targets.depth_m[i];
      targets.depth_m[i] =
          stored > 0.0f ? static_cast<float>(kNearPlaneM) / stored : std::numeric_limits<float>::infinity();
    }
  }
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return hal::make_error(hal::ErrorCode::kIo, "sim renderer: OpenGL error " + std::to_string(error));
  return {};
}

}  // namespace ravon::mocks::sim
