// HID wire protocol for bitmapped auxiliary displays: the USB HID class constants
// (HID 1.11 §7) and the Auxiliary Display usage page 0x14 usages (HID Usage Tables,
// "Auxiliary Display" page; called "Alphanumeric Display" in HUT 1.12 §18), shared by
// the host driver (driver/hid) and the simulated device (sim/hid). Only constants and
// plain structs live here, in the style of the Linux include/drm/gud.h header.
//
// How phosphor uses the page (HUT 1.12 Appendix 19.5.1 shows the intended shape):
//  * Feature report: Bitmap Size X, Bitmap Size Y, Bit Depth Format (constants the host
//    reads with GET_REPORT(Feature)); optionally Max Blit Size.
//  * Output report "Blit Report" (a logical collection): Blit Rectangle X1, Y1, X2, Y2
//    (inclusive corners) followed by Blit Data, an array of Buffered Bytes whose report
//    count is the largest payload one report carries.
//  * Optional Feature usage Display Brightness with its logical range.
//
// Bit Depth Format: the HUT code table was not available to us, so phosphor defines
// the value as bits per pixel of Blit Data (1, 2, 4 or 8) with rows packed most
// significant bit first, each blit row starting on a byte boundary. A device that
// reports another code (for example HUT's 0x14 "8-bit indexed, 555 palette") is refused
// with PHOSPHOR_ERROR_UNSUPPORTED rather than guessed at.
#pragma once

#include <cstdint>

namespace phosphor::hid::protocol {

// --- USB HID class (HID 1.11) ---------------------------------------------------------
inline constexpr uint8_t kInterfaceClassHid = 0x03;
inline constexpr uint8_t kDescriptorTypeHid = 0x21;
inline constexpr uint8_t kDescriptorTypeReport = 0x22;

// Class-specific requests (bRequest), HID 1.11 §7.2.
inline constexpr uint8_t kRequestGetReport = 0x01;
inline constexpr uint8_t kRequestGetIdle = 0x02;
inline constexpr uint8_t kRequestGetProtocol = 0x03;
inline constexpr uint8_t kRequestSetReport = 0x09;
inline constexpr uint8_t kRequestSetIdle = 0x0A;
inline constexpr uint8_t kRequestSetProtocol = 0x0B;

// Report types: the high byte of wValue in GET_REPORT/SET_REPORT; the low byte is the ID.
enum class ReportType : uint8_t { kInput = 1, kOutput = 2, kFeature = 3 };

// The HID class descriptor that follows the interface descriptor (HID 1.11 §6.2.1),
// with exactly one class descriptor (the report descriptor). Little-endian on the wire.
struct __attribute__((packed)) HidDescriptor {
  uint8_t bLength = 9;
  uint8_t bDescriptorType = kDescriptorTypeHid;
  uint16_t bcdHID = 0x0111;
  uint8_t bCountryCode = 0;
  uint8_t bNumDescriptors = 1;
  uint8_t bReportDescriptorType = kDescriptorTypeReport;
  uint16_t wReportDescriptorLength = 0;
};
static_assert(sizeof(HidDescriptor) == 9);

// --- Report descriptor item encoding (HID 1.11 §6.2.2) --------------------------------
// A short item's prefix byte: bTag(4) bType(2) bSize(2); bSize 3 means 4 data bytes.
enum class ItemType : uint8_t { kMain = 0, kGlobal = 1, kLocal = 2, kReserved = 3 };
inline constexpr uint8_t kLongItemPrefix = 0xFE;

// Main item tags.
inline constexpr uint8_t kMainInput = 0x8;
inline constexpr uint8_t kMainOutput = 0x9;
inline constexpr uint8_t kMainFeature = 0xB;
inline constexpr uint8_t kMainCollection = 0xA;
inline constexpr uint8_t kMainEndCollection = 0xC;

// Global item tags.
inline constexpr uint8_t kGlobalUsagePage = 0x0;
inline constexpr uint8_t kGlobalLogicalMinimum = 0x1;
inline constexpr uint8_t kGlobalLogicalMaximum = 0x2;
inline constexpr uint8_t kGlobalPhysicalMinimum = 0x3;
inline constexpr uint8_t kGlobalPhysicalMaximum = 0x4;
inline constexpr uint8_t kGlobalUnitExponent = 0x5;
inline constexpr uint8_t kGlobalUnit = 0x6;
inline constexpr uint8_t kGlobalReportSize = 0x7;
inline constexpr uint8_t kGlobalReportId = 0x8;
inline constexpr uint8_t kGlobalReportCount = 0x9;
inline constexpr uint8_t kGlobalPush = 0xA;
inline constexpr uint8_t kGlobalPop = 0xB;

// Local item tags.
inline constexpr uint8_t kLocalUsage = 0x0;
inline constexpr uint8_t kLocalUsageMinimum = 0x1;
inline constexpr uint8_t kLocalUsageMaximum = 0x2;
inline constexpr uint8_t kLocalDesignatorIndex = 0x3;
inline constexpr uint8_t kLocalDesignatorMinimum = 0x4;
inline constexpr uint8_t kLocalDesignatorMaximum = 0x5;
inline constexpr uint8_t kLocalStringIndex = 0x7;
inline constexpr uint8_t kLocalStringMinimum = 0x8;
inline constexpr uint8_t kLocalStringMaximum = 0x9;
inline constexpr uint8_t kLocalDelimiter = 0xA;

// Input/Output/Feature item data bits.
inline constexpr uint32_t kFlagConstant = 1u << 0;
inline constexpr uint32_t kFlagVariable = 1u << 1;
inline constexpr uint32_t kFlagRelative = 1u << 2;
inline constexpr uint32_t kFlagBufferedBytes = 1u << 8;

// Collection types.
inline constexpr uint8_t kCollectionPhysical = 0x00;
inline constexpr uint8_t kCollectionApplication = 0x01;
inline constexpr uint8_t kCollectionLogical = 0x02;

// An extended usage: usage page in the high 16 bits, usage ID in the low 16.
constexpr uint32_t usage(uint16_t page, uint16_t id) {
  return (static_cast<uint32_t>(page) << 16) | id;
}

// --- Auxiliary Display page 0x14 -------------------------------------------------------
inline constexpr uint16_t kPageAuxiliaryDisplay = 0x14;

inline constexpr uint16_t kUsageAuxiliaryDisplay = 0x02;  // CA: "Bitmapped Display" in HUT 1.12
inline constexpr uint16_t kUsageDisplayAttributesReport = 0x20;
inline constexpr uint16_t kUsageDisplayControlReport = 0x24;
inline constexpr uint16_t kUsageDisplayBrightness = 0x46;
inline constexpr uint16_t kUsageDisplayContrast = 0x47;
inline constexpr uint16_t kUsageBitmapSizeX = 0x80;
inline constexpr uint16_t kUsageBitmapSizeY = 0x81;
inline constexpr uint16_t kUsageMaxBlitSize = 0x82;
inline constexpr uint16_t kUsageBitDepthFormat = 0x83;
inline constexpr uint16_t kUsageDisplayOrientation = 0x84;
inline constexpr uint16_t kUsagePaletteReport = 0x85;
inline constexpr uint16_t kUsageBlitReport = 0x8A;
inline constexpr uint16_t kUsageBlitRectangleX1 = 0x8B;
inline constexpr uint16_t kUsageBlitRectangleY1 = 0x8C;
inline constexpr uint16_t kUsageBlitRectangleX2 = 0x8D;
inline constexpr uint16_t kUsageBlitRectangleY2 = 0x8E;
inline constexpr uint16_t kUsageBlitData = 0x8F;

// Bit Depth Format values phosphor accepts (see the header comment): bits per pixel.
inline constexpr bool is_supported_bit_depth(uint32_t bits) {
  return bits == 1 || bits == 2 || bits == 4 || bits == 8;
}

// Blit Data row length in bytes for a blit `width` pixels wide at `bits_per_pixel`.
constexpr uint32_t blit_row_bytes(uint32_t width, uint32_t bits_per_pixel) {
  return (width * bits_per_pixel + 7) / 8;
}

}  // namespace phosphor::hid::protocol
