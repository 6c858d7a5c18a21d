#include "driver/usb/libusb_error.h"

#include <libusb.h>

namespace phosphor::usb {

std::string permission_fix() {
  return std::string("install the udev rule shipped with phosphor: 'sudo cp ") + kUdevRulePath +
         " /etc/udev/rules.d/ && sudo udevadm control --reload && sudo udevadm trigger', then "
         "re-plug the display (the rule grants the logged-in user access via TAG+=\"uaccess\")";
}

Status libusb_status(int rc, const std::string& what) {
  if (rc >= 0) return Status::Ok();
  std::string detail = what + ": " + libusb_error_name(rc);
  ErrorCode code = ErrorCode::kIo;
  switch (rc) {
    case LIBUSB_ERROR_ACCESS:
      code = ErrorCode::kAccess;
      detail += "; no permission for the device node; " + permission_fix();
      break;
    case LIBUSB_ERROR_NO_DEVICE: code = ErrorCode::kNoDevice; break;
    case LIBUSB_ERROR_NOT_FOUND: code = ErrorCode::kNotFound; break;
    case LIBUSB_ERROR_BUSY:
      code = ErrorCode::kBusy;
      detail += "; the interface is claimed by another program or by a kernel driver that could "
                "not be detached (close the other program, or 'sudo rmmod gud')";
      break;
    case LIBUSB_ERROR_TIMEOUT: code = ErrorCode::kTimeout; break;
    case LIBUSB_ERROR_OVERFLOW: code = ErrorCode::kOverflow; break;
    case LIBUSB_ERROR_PIPE: code = ErrorCode::kPipe; break;
    case LIBUSB_ERROR_NOT_SUPPORTED: code = ErrorCode::kUnsupported; break;
    case LIBUSB_ERROR_INVALID_PARAM: code = ErrorCode::kInternal; break;
    case LIBUSB_ERROR_NO_MEM: code = ErrorCode::kLimit; break;
    default: code = ErrorCode::kIo; break;
  }
  return {code, detail};
}

}  // namespace phosphor::usb
