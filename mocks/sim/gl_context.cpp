#include "gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

namespace ravon::mocks::sim {
namespace {

hal::Error egl_error(const char* what) {
  return hal::Error{hal::ErrorCode::kIo, std::string("sim renderer: ") + what + " failed (EGL error 0x" + [] {
                      char buffer[16];
                      std::snprintf(buffer, sizeof buffer, "%x", static_cast<unsigned>(eglGetError()));
                      return std::string(buffer);
                    }() + "); Mesa's surfaceless EGL (libegl1, libgl1-mesa-dri) is required"};
}

}  // namespace

hal::Result<std::unique_ptr<GlContext>> GlContext::create() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr)
    return tl::unexpected(egl_error("eglGetProcAddress(eglGetPlatformDisplayEXT)"));
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return tl::unexpected(egl_error("eglGetPlatformDisplayEXT(surfaceless)"));
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return tl::unexpected(egl_error("eglInitialize"));
  std::unique_ptr<GlContext> context(new GlContext());
  context->display_ = display;
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return tl::unexpected(egl_error("eglBindAPI(OpenGL)"));
  // Rendering goes to a framebuffer object only, so the context needs no config (EGL_KHR_no_config_context).
  const EGLConfig config = EGL_NO_CONFIG_KHR;
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  context->context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context->context_ == EGL_NO_CONTEXT) return tl::unexpected(egl_error("eglCreateContext(GL 3.3 core)"));
  return context;
}

GlContext::~GlContext() {
  // The surfaceless display is one per process and shared by every context, so it is never terminated.
  if (context_ != nullptr) eglDestroyContext(display_, context_);
}

GlContext::Current::Current(const GlContext& context) : context_(context), lock_(context.mutex_) {
  ok_ = eglMakeCurrent(context_.display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_.context_) == EGL_TRUE;
}

GlContext::Current::~Current() {
  eglMakeCurrent(context_.display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace ravon::mocks::sim
