#include "driver/usb/gud_status.h"

#include "driver/protocol/gud.h"

namespace phosphor::usb {

Status gud_status_error(uint8_t status, uint8_t request, const std::string& where) {
  std::string detail = std::string(gud::request_name(request)) + " to " + where + " failed: device says " +
                       std::string(gud::status_name(status));
  switch (status) {
    case gud::kStatusOk:
      // The transfer failed (stalled) yet the device reports success.
      return {ErrorCode::kPipe, detail + " for a stalled request"};
    case gud::kStatusBusy: return {ErrorCode::kBusy, detail};
    case gud::kStatusRequestNotSupported: return {ErrorCode::kUnsupported, detail};
    case gud::kStatusProtocolError: return {ErrorCode::kProtocol, detail};
    case gud::kStatusInvalidParameter:
      return {ErrorCode::kUnsupported, detail + " (it rejected the parameters phosphor sent)"};
    case gud::kStatusError: return {ErrorCode::kIo, detail + " (an error inside the device)"};
    default:
      return {ErrorCode::kProtocol, detail + " (status value " + std::to_string(status) + " is not defined by GUD)"};
  }
}

}  // namespace phosphor::usb
