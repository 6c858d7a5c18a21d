// The shipped udev rule covers every VID:PID the driver looks for by default, and the
// permission error points at it.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "driver/protocol/gud.h"
#include "driver/usb/libusb_error.h"

namespace phosphor::usb {
namespace {

TEST(UdevRule, GrantsAccessToEveryDefaultGudId) {
  const char* root = std::getenv("PHOSPHOR_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  std::ifstream in(std::string(root) + "/" + kUdevRulePath);
  ASSERT_TRUE(in) << kUdevRulePath;
  std::stringstream text;
  text << in.rdbuf();
  for (const gud::UsbId& id : gud::kDefaultIds) {
    char line[128];
    std::snprintf(line, sizeof line, "ATTR{idVendor}==\"%04x\", ATTR{idProduct}==\"%04x\", TAG+=\"uaccess\"",
                  id.vendor, id.product);
    EXPECT_NE(text.str().find(line), std::string::npos) << line;
  }
}

TEST(LibusbStatus, AccessDeniedCarriesTheFix) {
  const Status s = libusb_status(-3 /* LIBUSB_ERROR_ACCESS */, "open usb 001:002 1d50:614d");
  EXPECT_EQ(s.code, ErrorCode::kAccess);
  EXPECT_NE(s.detail.find("LIBUSB_ERROR_ACCESS"), std::string::npos);
  EXPECT_NE(s.detail.find(kUdevRulePath), std::string::npos);
  EXPECT_EQ(libusb_status(-4, "x").code, ErrorCode::kNoDevice);
  EXPECT_EQ(libusb_status(-7, "x").code, ErrorCode::kTimeout);
  EXPECT_EQ(libusb_status(-9, "x").code, ErrorCode::kPipe);
  EXPECT_EQ(libusb_status(-8, "x").code, ErrorCode::kOverflow);
  EXPECT_TRUE(libusb_status(0, "x").ok());
}

}  // namespace
}  // namespace phosphor::usb
