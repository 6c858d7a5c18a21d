// GUD device status (GET_STATUS) → phosphor Status, in one place (the kernel's
// gud_status_to_errno(): BUSY→EBUSY, REQUEST_NOT_SUPPORTED→EOPNOTSUPP, PROTOCOL_ERROR→EPROTO,
// INVALID_PARAMETER→EINVAL, ERROR→EREMOTEIO).
#pragma once

#include <cstdint>
#include <string>

#include "driver/error.h"

namespace phosphor::usb {

// `request` is the GUD request that failed; `where` names the device.
Status gud_status_error(uint8_t status, uint8_t request, const std::string& where);

}  // namespace phosphor::usb
