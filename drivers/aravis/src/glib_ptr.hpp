#pragma once
// RAII for the GLib objects Aravis hands out.
#include <arv.h>

#include <memory>
#include <string>

namespace ravon::aravis {

struct GObjectUnref {
  void operator()(void* object) const {
    if (object != nullptr) g_object_unref(object);
  }
};
template <typename T>
using GObjectPtr = std::unique_ptr<T, GObjectUnref>;

struct GErrorFree {
  void operator()(GError* error) const { g_error_free(error); }
};

// An out-parameter for Aravis calls: `ErrorSlot error; arv_x(..., error.out()); if (error) ...`.
class ErrorSlot {
 public:
  GError** out() {
    error_.reset();
    raw_ = nullptr;
    return &raw_;
  }
  explicit operator bool() {
    adopt();
    return error_ != nullptr;
  }
  std::string message() {
    adopt();
    return error_ ? std::string(error_->message) : std::string();
  }
  // The camera did not answer (or the link failed), as opposed to refusing a value.
  bool transport_failure() {
    adopt();
    if (!error_ || error_->domain != ARV_DEVICE_ERROR) return false;
    return error_->code == ARV_DEVICE_ERROR_TIMEOUT || error_->code == ARV_DEVICE_ERROR_TRANSFER_ERROR ||
           error_->code == ARV_DEVICE_ERROR_NOT_CONNECTED || error_->code == ARV_DEVICE_ERROR_PROTOCOL_ERROR;
  }

 private:
  void adopt() {
    if (raw_ != nullptr) {
      error_.reset(raw_);
      raw_ = nullptr;
    }
  }
  GError* raw_ = nullptr;
  std::unique_ptr<GError, GErrorFree> error_;
};

}  // namespace ravon::aravis
