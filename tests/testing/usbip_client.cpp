#include "tests/testing/usbip_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "driver/protocol/usbip.h"
#include "sim/bridge/in_process_link.h"

namespace phosphor::testing {

namespace {

using usbip::read_exact;
using usbip::send_all;

int connect_local(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

UsbipDeviceRecord parse_record(const uint8_t* bytes) {
  const usbip::DeviceRecord r = usbip::parse_device_record(bytes);
  UsbipDeviceRecord d;
  d.path = r.path;
  d.busid = r.busid;
  d.busnum = r.busnum;
  d.devnum = r.devnum;
  d.speed = r.speed;
  d.vendor = r.vendor;
  d.product = r.product;
  d.bcd_device = r.bcd_device;
  d.num_interfaces = r.num_interfaces;
  return d;
}

std::vector<uint8_t> op_request(uint16_t code) {
  std::vector<uint8_t> b;
  usbip::append(b, usbip::OpHeader{usbip::kProtocolVersion, code, 0});
  return b;
}

}  // namespace

Status usbip_devlist(int port, std::vector<UsbipDeviceRecord>& out) {
  const int fd = connect_local(port);
  if (fd < 0) return {ErrorCode::kIo, "connect: " + std::string(std::strerror(errno))};
  Status s = Status::Ok();
  uint8_t hdr[usbip::kOpHeaderSize + 4];
  if (!send_all(fd, op_request(usbip::kOpReqDevlist)) || !read_exact(fd, hdr, sizeof hdr) ||
      usbip::parse_op_header(hdr).code != usbip::kOpRepDevlist) {
    s = {ErrorCode::kProtocol, "bad OP_REP_DEVLIST"};
  } else {
    const uint32_t n = usbip::parse_device_count(hdr + usbip::kOpHeaderSize);
    for (uint32_t i = 0; i < n && i < 16 && s.ok(); ++i) {
      uint8_t rec[usbip::kDeviceRecordSize];
      if (!read_exact(fd, rec, sizeof rec)) {
        s = {ErrorCode::kProtocol, "short device record"};
        break;
      }
      UsbipDeviceRecord d = parse_record(rec);
      for (int k = 0; k < d.num_interfaces; ++k) {
        uint8_t itf[usbip::kInterfaceRecordSize];
        if (!read_exact(fd, itf, sizeof itf)) {
          s = {ErrorCode::kProtocol, "short interface record"};
          break;
        }
        d.interface_classes.push_back(usbip::parse_interface_record(itf).interface_class);
      }
      out.push_back(d);
    }
  }
  ::close(fd);
  return s;
}

UsbipLink::~UsbipLink() {
  if (fd_ >= 0) ::close(fd_);
}

Status UsbipLink::attach(int port, const std::string& busid, std::unique_ptr<UsbipLink>& out) {
  auto link = std::unique_ptr<UsbipLink>(new UsbipLink());
  link->busid_ = busid;
  link->fd_ = connect_local(port);
  if (link->fd_ < 0) return {ErrorCode::kNoDevice, "connect: " + std::string(std::strerror(errno))};
  std::vector<uint8_t> req = op_request(usbip::kOpReqImport);
  usbip::append_busid(req, busid);
  uint8_t hdr[usbip::kOpHeaderSize];
  if (!send_all(link->fd_, req) || !read_exact(link->fd_, hdr, sizeof hdr)) {
    return {ErrorCode::kProtocol, "bad OP_REP_IMPORT"};
  }
  const usbip::OpHeader reply = usbip::parse_op_header(hdr);
  if (reply.code != usbip::kOpRepImport) return {ErrorCode::kProtocol, "bad OP_REP_IMPORT"};
  if (reply.status != 0) return {ErrorCode::kNotFound, "server refused to import busid " + busid};
  uint8_t rec[usbip::kDeviceRecordSize];
  if (!read_exact(link->fd_, rec, sizeof rec)) return {ErrorCode::kProtocol, "short import record"};
  link->record_ = parse_record(rec);
  link->identity_.vendor_id = link->record_.vendor;
  link->identity_.product_id = link->record_.product;
  link->identity_.bus = static_cast<int>(link->record_.busnum);
  link->identity_.address = static_cast<int>(link->record_.devnum);

  // Enumerate as a host would: configuration descriptor header, then all of it.
  std::vector<uint8_t> config(9);
  size_t got = 0;
  if (Status s = link->control_in(0x80, 6, 0x0200, 0, config, got, 1000); !s.ok() || got < 9) {
    return s.ok() ? Status{ErrorCode::kProtocol, "short configuration descriptor"} : s;
  }
  config.resize(static_cast<size_t>(config[2] | (config[3] << 8)));
  if (Status s = link->control_in(0x80, 6, 0x0200, 0, config, got, 1000); !s.ok()) return s;
  config.resize(got);
  link->interfaces_ = sim::bridge::parse_configuration(config);
  out = std::move(link);
  return Status::Ok();
}

Status UsbipLink::submit(uint32_t direction, uint8_t endpoint, const uint8_t setup[8], std::span<const uint8_t> out_data,
                         size_t in_length, std::vector<uint8_t>& in, size_t& actual, int timeout_ms) {
  const uint32_t seq = ++seq_;
  usbip::CmdSubmit cmd;
  cmd.basic.seqnum = seq;
  cmd.basic.devid = (record_.busnum << 16) | record_.devnum;
  cmd.basic.direction = direction;
  cmd.basic.ep = endpoint & 0x0f;
  cmd.transfer_buffer_length = static_cast<uint32_t>(direction ? in_length : out_data.size());
  cmd.start_frame = 0;
  if (setup) std::memcpy(cmd.setup, setup, 8);
  std::vector<uint8_t> h;
  usbip::append(h, cmd);
  if (!direction) h.insert(h.end(), out_data.begin(), out_data.end());
  if (!send_all(fd_, h)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    uint8_t r[usbip::kHeaderSize];
    if (::poll(&p, 1, timeout_ms) == 0) {
      usbip::CmdUnlink unlink;
      unlink.basic.seqnum = ++seq_;
      unlink.unlink_seqnum = seq;
      std::vector<uint8_t> u;
      usbip::append(u, unlink);
      ++unlinks_;
      if (!send_all(fd_, u)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
      // Now wait for RET_UNLINK, or a RET_SUBMIT that raced it.
      if (!read_exact(fd_, r, sizeof r)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
      const usbip::RetSubmit raced = usbip::parse_ret_submit(r);
      if (raced.basic.command == usbip::kRetSubmit && raced.basic.seqnum == seq && direction) {
        std::vector<uint8_t> skip(std::min<size_t>(raced.actual_length, in_length));
        read_exact(fd_, skip.data(), skip.size());
      }
      return {ErrorCode::kTimeout, describe() + ": no answer, unlinked"};
    }
    if (!read_exact(fd_, r, sizeof r)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
    const usbip::RetSubmit ret = usbip::parse_ret_submit(r);
    if (ret.basic.command != usbip::kRetSubmit || ret.basic.seqnum != seq) {
      return {ErrorCode::kProtocol, describe() + ": unexpected reply"};
    }
    actual = ret.actual_length;
    if (direction) {
      if (actual > in_length) return {ErrorCode::kOverflow, describe() + ": reply longer than asked"};
      in.resize(actual);
      if (actual && !read_exact(fd_, in.data(), actual)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
    }
    if (ret.status == -EPIPE) return {ErrorCode::kPipe, describe() + ": stall"};
    if (ret.status == -ESHUTDOWN || ret.status == -ENODEV) return {ErrorCode::kNoDevice, describe() + ": device gone"};
    if (ret.status != 0) return {ErrorCode::kIo, describe() + ": status " + std::to_string(ret.status)};
    return Status::Ok();
  }
}

Status UsbipLink::control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                             std::span<uint8_t> buffer, size_t& received, int timeout_ms) {
  uint8_t setup[8];
  const sim::usb::SetupPacket sp{request_type, request, value, index, static_cast<uint16_t>(std::min<size_t>(buffer.size(), 0xffff))};
  sp.serialize(setup);
  std::vector<uint8_t> in;
  size_t actual = 0;
  received = 0;
  Status s = submit(1, 0, setup, {}, sp.length, in, actual, timeout_ms);
  if (!s.ok()) return s;
  std::copy(in.begin(), in.end(), buffer.begin());
  received = in.size();
  return s;
}

Status UsbipLink::control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                              std::span<const uint8_t> data, int timeout_ms) {
  uint8_t setup[8];
  const sim::usb::SetupPacket sp{request_type, request, value, index, static_cast<uint16_t>(data.size())};
  sp.serialize(setup);
  std::vector<uint8_t> in;
  size_t actual = 0;
  return submit(0, 0, setup, data, 0, in, actual, timeout_ms);
}

Status UsbipLink::bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int timeout_ms) {
  std::vector<uint8_t> in;
  sent = 0;
  Status s = submit(0, endpoint, nullptr, data, 0, in, sent, timeout_ms);
  return s;
}

}  // namespace phosphor::testing
