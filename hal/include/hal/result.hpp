#pragma once
// Value-or-typed-error returns for every hal interface: nothing on a hot path throws.
#include <string>
#include <tl/expected.hpp>

namespace ravon::hal {

enum class ErrorCode {
  kTimeout,       // nothing arrived within the wait; try again
  kStopped,       // the device is not started, or was stopped while waiting
  kEndOfStream,   // a finite source (dataset, recording) has no more data
  kDisconnected,  // the device vanished; it may come back
  kInvalidData,   // data arrived but failed validation
  kConfig,        // a configuration value was refused
  kIo,            // an operating-system or transport error
};

const char* to_string(ErrorCode code);

struct Error {
  ErrorCode code;
  std::string message;
};

template <typename T>
using Result = tl::expected<T, Error>;
using Status = tl::expected<void, Error>;

inline tl::unexpected<Error> make_error(ErrorCode code, std::string message = {}) {
  return tl::unexpected<Error>(Error{code, std::move(message)});
}

}  // namespace ravon::hal
