// Error vocabulary shared by every room: one enum of named codes, one exception type
// for bad user input, and a small Status for transport calls (libusb-style).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace phosphor {

enum class ErrorCode {
  kOk = 0,
  kInvalidInput,    // a scene, image, spec or flag that cannot be used as given
  kIo,              // a file could not be read or written
  kLimit,           // a size past a documented bound
  kNotFound,        // a device, preset or method that does not exist
  kAccess,          // permission denied (EACCES)
  kBusy,            // device busy
  kTimeout,         // device did not answer in time
  kPipe,            // endpoint stalled
  kNoDevice,        // device disappeared
  kProtocol,        // device reply malformed or out of bounds
  kOverflow,        // device sent more than asked
  kUnsupported,     // device or display lacks the feature
  kInternal,        // a broken invariant: a bug in phosphor
};

// Stable, grep-able name for a code ("PHOSPHOR_ERROR_TIMEOUT").
std::string_view error_name(ErrorCode code);
// One-line human description of a code.
std::string_view error_message(ErrorCode code);

// Thrown at input boundaries (parsers, CLI, file writers). `what()` already names the
// input, the place and the fix; callers print it and exit non-zero.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

// Result of a device operation: a code plus the context that produced it.
struct Status {
  ErrorCode code = ErrorCode::kOk;
  std::string detail;

  bool ok() const { return code == ErrorCode::kOk; }
  static Status Ok() { return {}; }
  std::string to_string() const;
};

}  // namespace phosphor
