#include "driver/protocol/usbip.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace phosphor::usbip {

namespace {

void put16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v >> 8));
  b.push_back(static_cast<uint8_t>(v));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  put16(b, static_cast<uint16_t>(v >> 16));
  put16(b, static_cast<uint16_t>(v));
}
uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
uint32_t get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
int32_t get_s32(const uint8_t* p) { return static_cast<int32_t>(get32(p)); }

// A fixed-size, NUL-padded string field.
void put_text(std::vector<uint8_t>& b, const std::string& s, size_t field) {
  const size_t n = std::min(s.size(), field - 1);
  b.insert(b.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
  b.resize(b.size() + field - n, 0);
}
std::string get_text(const uint8_t* p, size_t field) {
  const auto* c = reinterpret_cast<const char*>(p);
  return std::string(c, strnlen(c, field));
}

void put_basic(std::vector<uint8_t>& b, const BasicHeader& h) {
  put32(b, h.command);
  put32(b, h.seqnum);
  put32(b, h.devid);
  put32(b, h.direction);
  put32(b, h.ep);
}

// Pads a header being built from `start` to kHeaderSize.
void finish_header(std::vector<uint8_t>& b, size_t start) { b.resize(start + kHeaderSize, 0); }

}  // namespace

void append(std::vector<uint8_t>& out, const OpHeader& h) {
  put16(out, h.version);
  put16(out, h.code);
  put32(out, h.status);
}

OpHeader parse_op_header(const uint8_t* p) { return {get16(p), get16(p + 2), get32(p + 4)}; }

void append(std::vector<uint8_t>& out, const DeviceRecord& r) {
  put_text(out, r.path, 256);
  put_text(out, r.busid, kBusidSize);
  put32(out, r.busnum);
  put32(out, r.devnum);
  put32(out, r.speed);
  put16(out, r.vendor);
  put16(out, r.product);
  put16(out, r.bcd_device);
  out.insert(out.end(), {r.device_class, r.device_subclass, r.device_protocol, r.configuration_value,
                         r.num_configurations, r.num_interfaces});
}

DeviceRecord parse_device_record(const uint8_t* p) {
  DeviceRecord r;
  r.path = get_text(p, 256);
  r.busid = get_text(p + 256, kBusidSize);
  r.busnum = get32(p + 288);
  r.devnum = get32(p + 292);
  r.speed = get32(p + 296);
  r.vendor = get16(p + 300);
  r.product = get16(p + 302);
  r.bcd_device = get16(p + 304);
  r.device_class = p[306];
  r.device_subclass = p[307];
  r.device_protocol = p[308];
  r.configuration_value = p[309];
  r.num_configurations = p[310];
  r.num_interfaces = p[311];
  return r;
}

void append(std::vector<uint8_t>& out, const InterfaceRecord& r) {
  out.insert(out.end(), {r.interface_class, r.interface_subclass, r.interface_protocol, 0});
}

InterfaceRecord parse_interface_record(const uint8_t* p) { return {p[0], p[1], p[2]}; }

void append_device_count(std::vector<uint8_t>& out, uint32_t count) { put32(out, count); }

uint32_t parse_device_count(const uint8_t* p) { return get32(p); }

void append_busid(std::vector<uint8_t>& out, const std::string& busid) { put_text(out, busid, kBusidSize); }

void append(std::vector<uint8_t>& out, const CmdSubmit& h) {
  const size_t start = out.size();
  put_basic(out, h.basic);
  put32(out, h.transfer_flags);
  put32(out, h.transfer_buffer_length);
  put32(out, static_cast<uint32_t>(h.start_frame));
  put32(out, h.number_of_packets);
  put32(out, static_cast<uint32_t>(h.interval));
  out.insert(out.end(), h.setup, h.setup + 8);
  finish_header(out, start);
}

void append(std::vector<uint8_t>& out, const RetSubmit& h) {
  const size_t start = out.size();
  put_basic(out, h.basic);
  put32(out, static_cast<uint32_t>(h.status));
  put32(out, h.actual_length);
  put32(out, static_cast<uint32_t>(h.start_frame));
  put32(out, h.number_of_packets);
  put32(out, h.error_count);
  finish_header(out, start);
}

void append(std::vector<uint8_t>& out, const CmdUnlink& h) {
  const size_t start = out.size();
  put_basic(out, h.basic);
  put32(out, h.unlink_seqnum);
  finish_header(out, start);
}

void append(std::vector<uint8_t>& out, const RetUnlink& h) {
  const size_t start = out.size();
  put_basic(out, h.basic);
  put32(out, static_cast<uint32_t>(h.status));
  finish_header(out, start);
}

BasicHeader parse_basic(const uint8_t* p) { return {get32(p), get32(p + 4), get32(p + 8), get32(p + 12), get32(p + 16)}; }

CmdSubmit parse_cmd_submit(const uint8_t* p) {
  CmdSubmit h;
  h.basic = parse_basic(p);
  h.transfer_flags = get32(p + 20);
  h.transfer_buffer_length = get32(p + 24);
  h.start_frame = get_s32(p + 28);
  h.number_of_packets = get32(p + 32);
  h.interval = get_s32(p + 36);
  std::memcpy(h.setup, p + 40, 8);
  return h;
}

RetSubmit parse_ret_submit(const uint8_t* p) {
  RetSubmit h;
  h.basic = parse_basic(p);
  h.status = get_s32(p + 20);
  h.actual_length = get32(p + 24);
  h.start_frame = get_s32(p + 28);
  h.number_of_packets = get32(p + 32);
  h.error_count = get32(p + 36);
  return h;
}

CmdUnlink parse_cmd_unlink(const uint8_t* p) {
  CmdUnlink h;
  h.basic = parse_basic(p);
  h.unlink_seqnum = get32(p + 20);
  return h;
}

RetUnlink parse_ret_unlink(const uint8_t* p) {
  RetUnlink h;
  h.basic = parse_basic(p);
  h.status = get_s32(p + 20);
  return h;
}

bool read_exact(int fd, void* buffer, size_t n) {
  auto* p = static_cast<uint8_t*>(buffer);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

bool send_all(int fd, const void* data, size_t n) {
  const auto* p = static_cast<const uint8_t*>(data);
  while (n > 0) {
    const ssize_t r = ::send(fd, p, n, MSG_NOSIGNAL);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

}  // namespace phosphor::usbip
