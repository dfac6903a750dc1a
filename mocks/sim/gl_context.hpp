#pragma once
// A headless OpenGL 3.3 core context on Mesa's EGL surfaceless platform (no window, no display server).
#include <memory>
#include <mutex>

#include "hal/result.hpp"

namespace ravon::mocks::sim {

class GlContext {
 public:
  static hal::Result<std::unique_ptr<GlContext>> create();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread for the guard's lifetime, so that a world built on one
  // thread can render on another (one thread at a time).
  class Current {
   public:
    explicit Current(const GlContext& context);
    ~Current();
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;
    bool ok() const { return ok_; }

   private:
    const GlContext& context_;
    std::unique_lock<std::mutex> lock_;
    bool ok_ = false;
  };

 private:
  GlContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace ravon::mocks::sim
