#include "driver/error.h"

namespace phosphor {

std::string_view error_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return "PHOSPHOR_OK";
    case ErrorCode::kInvalidInput: return "PHOSPHOR_ERROR_INVALID_INPUT";
    case ErrorCode::kIo: return "PHOSPHOR_ERROR_IO";
    case ErrorCode::kLimit: return "PHOSPHOR_ERROR_LIMIT";
    case ErrorCode::kNotFound: return "PHOSPHOR_ERROR_NOT_FOUND";
    case ErrorCode::kAccess: return "PHOSPHOR_ERROR_ACCESS";
    case ErrorCode::kBusy: return "PHOSPHOR_ERROR_BUSY";
    case ErrorCode::kTimeout: return "PHOSPHOR_ERROR_TIMEOUT";
    case ErrorCode::kPipe: return "PHOSPHOR_ERROR_PIPE";
    case ErrorCode::kNoDevice: return "PHOSPHOR_ERROR_NO_DEVICE";
    case ErrorCode::kProtocol: return "PHOSPHOR_ERROR_PROTOCOL";
    case ErrorCode::kOverflow: return "PHOSPHOR_ERROR_OVERFLOW";
    case ErrorCode::kUnsupported: return "PHOSPHOR_ERROR_UNSUPPORTED";
    case ErrorCode::kInternal: return "PHOSPHOR_ERROR_INTERNAL";
  }
  return "PHOSPHOR_ERROR_UNKNOWN";
}

std::string_view error_message(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return "success";
    case ErrorCode::kInvalidInput: return "invalid input";
    case ErrorCode::kIo: return "input/output error";
    case ErrorCode::kLimit: return "size limit exceeded";
    case ErrorCode::kNotFound: return "not found";
    case ErrorCode::kAccess: return "access denied (insufficient permissions)";
    case ErrorCode::kBusy: return "device busy";
    case ErrorCode::kTimeout: return "operation timed out";
    case ErrorCode::kPipe: return "endpoint stalled (pipe error)";
    case ErrorCode::kNoDevice: return "no such device (it may have been disconnected)";
    case ErrorCode::kProtocol: return "protocol error: malformed device reply";
    case ErrorCode::kOverflow: return "overflow: device sent more data than requested";
    case ErrorCode::kUnsupported: return "operation not supported by the device or display";
    case ErrorCode::kInternal: return "internal error";
  }
  return "unknown error";
}

std::string Status::to_string() const {
  std::string s(error_name(code));
  s += ": ";
  s += error_message(code);
  if (!detail.empty()) {
    s += " (";
    s += detail;
    s += ")";
  }
  return s;
}

}  // namespace phosphor
