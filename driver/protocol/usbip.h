// USB/IP protocol: the wire structures and constants, shared by the USB/IP server that
// exports a simulated device (sim/bridge/usbip_server) and the client the tests drive it
// with (tests/testing/usbip_client), so both speak one framing.
//
// Source: the Linux kernel's Documentation/usb/usbip_protocol.rst and
// drivers/usb/usbip/usbip_common.h (struct usbip_header and its union of basic headers).
// Everything on the wire is big-endian ("network byte order"); build and parse only through
// the helpers below, which do the byte order explicitly.
//
// A connection starts in the operation phase (8-byte op header, then a body):
//   OP_REQ_DEVLIST            -> OP_REP_DEVLIST: count, then per device a 312-byte device
//                                record followed by a 4-byte record per interface
//   OP_REQ_IMPORT + 32-byte busid -> OP_REP_IMPORT: status 0 and the device record, or 1
// After a successful import it carries URBs, each a 48-byte header (+ data):
//   USBIP_CMD_SUBMIT (+ OUT data) -> USBIP_RET_SUBMIT (+ IN data, actual_length bytes)
//   USBIP_CMD_UNLINK              -> USBIP_RET_UNLINK (status -ECONNRESET when it was pending)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace phosphor::usbip {

inline constexpr uint16_t kProtocolVersion = 0x0111;

// ---- operation phase --------------------------------------------------------------------

inline constexpr uint16_t kOpReqDevlist = 0x8005;
inline constexpr uint16_t kOpRepDevlist = 0x0005;
inline constexpr uint16_t kOpReqImport = 0x8003;
inline constexpr uint16_t kOpRepImport = 0x0003;
inline constexpr size_t kOpHeaderSize = 8;
inline constexpr size_t kBusidSize = 32;            // NUL-padded
inline constexpr size_t kDeviceRecordSize = 312;
inline constexpr size_t kInterfaceRecordSize = 4;  // class, subclass, protocol, padding

struct OpHeader {
  uint16_t version = kProtocolVersion;
  uint16_t code = 0;
  uint32_t status = 0;  // 0 OK; OP_REQ_*: always 0
};

// The exported device as OP_REP_DEVLIST and OP_REP_IMPORT describe it (usbip_usb_device).
struct DeviceRecord {
  std::string path;   // sysfs path, at most 255 bytes on the wire
  std::string busid;  // "1-1", at most 31 bytes
  uint32_t busnum = 0, devnum = 0;
  uint32_t speed = 0;  // enum usb_device_speed: 2 full, 3 high
  uint16_t vendor = 0, product = 0, bcd_device = 0;
  uint8_t device_class = 0, device_subclass = 0, device_protocol = 0;
  uint8_t configuration_value = 0, num_configurations = 0, num_interfaces = 0;
};

// One interface of the exported device, after its device record in OP_REP_DEVLIST.
struct InterfaceRecord {
  uint8_t interface_class = 0, interface_subclass = 0, interface_protocol = 0;
};

void append(std::vector<uint8_t>& out, const OpHeader& h);
OpHeader parse_op_header(const uint8_t* p);  // kOpHeaderSize bytes
void append(std::vector<uint8_t>& out, const DeviceRecord& r);
DeviceRecord parse_device_record(const uint8_t* p);  // kDeviceRecordSize bytes
void append(std::vector<uint8_t>& out, const InterfaceRecord& r);
InterfaceRecord parse_interface_record(const uint8_t* p);  // kInterfaceRecordSize bytes
// OP_REP_DEVLIST's body starts with the number of device records (4 bytes).
void append_device_count(std::vector<uint8_t>& out, uint32_t count);
uint32_t parse_device_count(const uint8_t* p);
// OP_REQ_IMPORT's body: the busid, NUL-padded to kBusidSize (longer ids are cut to 31).
void append_busid(std::vector<uint8_t>& out, const std::string& busid);

// ---- URB phase ---------------------------------------------------------------------------

inline constexpr uint32_t kCmdSubmit = 1;
inline constexpr uint32_t kCmdUnlink = 2;
inline constexpr uint32_t kRetSubmit = 3;
inline constexpr uint32_t kRetUnlink = 4;
inline constexpr uint32_t kDirOut = 0;
inline constexpr uint32_t kDirIn = 1;
inline constexpr size_t kHeaderSize = 48;
inline constexpr uint32_t kNotIsochronous = 0xffffffffu;  // number_of_packets of a non-iso URB

// usbip_header_basic: the first 20 bytes of every URB-phase header.
struct BasicHeader {
  uint32_t command = 0;
  uint32_t seqnum = 0;
  uint32_t devid = 0;      // busnum << 16 | devnum; 0 in replies
  uint32_t direction = 0;  // kDirOut / kDirIn; 0 in replies
  uint32_t ep = 0;         // endpoint number without the direction bit; 0 in replies
};

struct CmdSubmit {
  BasicHeader basic{kCmdSubmit};
  uint32_t transfer_flags = 0;
  uint32_t transfer_buffer_length = 0;
  int32_t start_frame = 0;
  uint32_t number_of_packets = kNotIsochronous;
  int32_t interval = 0;
  uint8_t setup[8] = {};  // the SETUP packet of a control transfer (ep 0)
};

struct RetSubmit {
  BasicHeader basic{kRetSubmit};
  int32_t status = 0;  // 0 or a negative errno (-EPIPE: stall, -ESHUTDOWN: gone)
  uint32_t actual_length = 0;
  int32_t start_frame = 0;
  uint32_t number_of_packets = 0;
  uint32_t error_count = 0;
};

struct CmdUnlink {
  BasicHeader basic{kCmdUnlink};
  uint32_t unlink_seqnum = 0;  // the CMD_SUBMIT to cancel
};

struct RetUnlink {
  BasicHeader basic{kRetUnlink};
  int32_t status = 0;  // -ECONNRESET: it was pending and is cancelled; 0: it had completed
};

// Each appends exactly kHeaderSize bytes (unused tail zeroed).
void append(std::vector<uint8_t>& out, const CmdSubmit& h);
void append(std::vector<uint8_t>& out, const RetSubmit& h);
void append(std::vector<uint8_t>& out, const CmdUnlink& h);
void append(std::vector<uint8_t>& out, const RetUnlink& h);

// Each reads a kHeaderSize-byte header; check basic.command first (parse_basic).
BasicHeader parse_basic(const uint8_t* p);
CmdSubmit parse_cmd_submit(const uint8_t* p);
RetSubmit parse_ret_submit(const uint8_t* p);
CmdUnlink parse_cmd_unlink(const uint8_t* p);
RetUnlink parse_ret_unlink(const uint8_t* p);

// ---- stream helpers ----------------------------------------------------------------------

// Reads exactly n bytes from a socket (retrying EINTR); false on EOF or error.
bool read_exact(int fd, void* buffer, size_t n);
// Sends all n bytes (MSG_NOSIGNAL: a vanished peer is an error, not SIGPIPE); false on error.
bool send_all(int fd, const void* data, size_t n);
inline bool send_all(int fd, const std::vector<uint8_t>& data) { return send_all(fd, data.data(), data.size()); }

}  // namespace phosphor::usbip
