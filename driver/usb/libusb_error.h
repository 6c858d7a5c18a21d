// libusb return codes → phosphor Status, in one place, carrying libusb's own error name and
// the fix where the user can apply one (permissions: the udev rule).
#pragma once

#include <string>

#include "driver/error.h"

namespace phosphor::usb {

// The udev rule shipped in the repository, for messages.
inline constexpr const char* kUdevRulePath = "udev/70-phosphor.rules";

// `rc` is a libusb_error (negative) or a libusb_transfer_status mapped by the caller;
// `what` says which operation on which device ("open usb 001:004 1d50:614d").
Status libusb_status(int rc, const std::string& what);

// How to give the current user access to USB display nodes.
std::string permission_fix();

}  // namespace phosphor::usb
