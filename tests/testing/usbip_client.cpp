#include "tests/testing/usbip_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sim/bridge/in_process_link.h"

namespace phosphor::testing {

namespace {

void put16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v >> 8));
  b.push_back(static_cast<uint8_t>(v));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  put16(b, static_cast<uint16_t>(v >> 16));
  put16(b, static_cast<uint16_t>(v));
}
uint32_t get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

bool read_all(int fd, void* buf, size_t n) {
  auto* p = static_cast<uint8_t*>(buf);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}
bool write_all(int fd, const std::vector<uint8_t>& b) {
  size_t done = 0;
  while (done < b.size()) {
    const ssize_t r = ::send(fd, b.data() + done, b.size() - done, MSG_NOSIGNAL);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    done += static_cast<size_t>(r);
  }
  return true;
}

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

UsbipDeviceRecord parse_record(const uint8_t* r) {
  UsbipDeviceRecord d;
  d.path.assign(reinterpret_cast<const char*>(r), strnlen(reinterpret_cast<const char*>(r), 256));
  d.busid.assign(reinterpret_cast<const char*>(r + 256), strnlen(reinterpret_cast<const char*>(r + 256), 32));
  d.busnum = get32(r + 288);
  d.devnum = get32(r + 292);
  d.speed = get32(r + 296);
  d.vendor = get16(r + 300);
  d.product = get16(r + 302);
  d.bcd_device = get16(r + 304);
  d.num_interfaces = r[311];
  return d;
}

std::vector<uint8_t> op_header(uint16_t code) {
  std::vector<uint8_t> b;
  put16(b, 0x0111);
  put16(b, code);
  put32(b, 0);
  return b;
}

}  // namespace

Status usbip_devlist(int port, std::vector<UsbipDeviceRecord>& out) {
  const int fd = connect_local(port);
  if (fd < 0) return {ErrorCode::kIo, "connect: " + std::string(std::strerror(errno))};
  Status s = Status::Ok();
  uint8_t hdr[12];
  if (!write_all(fd, op_header(0x8005)) || !read_all(fd, hdr, sizeof hdr) || get16(hdr + 2) != 0x0005) {
    s = {ErrorCode::kProtocol, "bad OP_REP_DEVLIST"};
  } else {
    const uint32_t n = get32(hdr + 8);
    for (uint32_t i = 0; i < n && i < 16 && s.ok(); ++i) {
      uint8_t rec[312];
      if (!read_all(fd, rec, sizeof rec)) {
        s = {ErrorCode::kProtocol, "short device record"};
        break;
      }
      UsbipDeviceRecord d = parse_record(rec);
      for (int k = 0; k < d.num_interfaces; ++k) {
        uint8_t itf[4];
        if (!read_all(fd, itf, 4)) {
          s = {ErrorCode::kProtocol, "short interface record"};
          break;
        }
        d.interface_classes.push_back(itf[0]);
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
  std::vector<uint8_t> req = op_header(0x8003);
  std::vector<uint8_t> id(32, 0);
  std::memcpy(id.data(), busid.data(), std::min<size_t>(busid.size(), 31));
  req.insert(req.end(), id.begin(), id.end());
  uint8_t hdr[8];
  if (!write_all(link->fd_, req) || !read_all(link->fd_, hdr, sizeof hdr) || get16(hdr + 2) != 0x0003) {
    return {ErrorCode::kProtocol, "bad OP_REP_IMPORT"};
  }
  if (get32(hdr + 4) != 0) return {ErrorCode::kNotFound, "server refused to import busid " + busid};
  uint8_t rec[312];
  if (!read_all(link->fd_, rec, sizeof rec)) return {ErrorCode::kProtocol, "short import record"};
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
  std::vector<uint8_t> h;
  put32(h, 1);
  put32(h, seq);
  put32(h, (record_.busnum << 16) | record_.devnum);
  put32(h, direction);
  put32(h, endpoint & 0x0f);
  put32(h, 0);  // transfer_flags
  put32(h, static_cast<uint32_t>(direction ? in_length : out_data.size()));
  put32(h, 0);
  put32(h, 0xffffffffu);  // not isochronous
  put32(h, 0);
  for (int i = 0; i < 8; ++i) h.push_back(setup ? setup[i] : 0);
  if (!direction) h.insert(h.end(), out_data.begin(), out_data.end());
  if (!write_all(fd_, h)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) == 0) {
      std::vector<uint8_t> u;
      put32(u, 2);
      put32(u, ++seq_);
      put32(u, 0);
      put32(u, 0);
      put32(u, 0);
      put32(u, seq);
      u.resize(48, 0);
      ++unlinks_;
      if (!write_all(fd_, u)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
      timeout_ms = 1000;  // now wait for RET_UNLINK (or a RET_SUBMIT that raced it)
      uint8_t r[48];
      if (!read_all(fd_, r, 48)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
      if (get32(r) == 3 && get32(r + 4) == seq && direction) {
        std::vector<uint8_t> skip(get32(r + 24));
        read_all(fd_, skip.data(), skip.size());
      }
      return {ErrorCode::kTimeout, describe() + ": no answer, unlinked"};
    }
    uint8_t r[48];
    if (!read_all(fd_, r, 48)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
    if (get32(r) != 3 || get32(r + 4) != seq) return {ErrorCode::kProtocol, describe() + ": unexpected reply"};
    const int status = static_cast<int>(get32(r + 20));
    actual = get32(r + 24);
    if (direction) {
      if (actual > in_length) return {ErrorCode::kOverflow, describe() + ": reply longer than asked"};
      in.resize(actual);
      if (actual && !read_all(fd_, in.data(), actual)) return {ErrorCode::kNoDevice, describe() + ": connection lost"};
    }
    if (status == -EPIPE) return {ErrorCode::kPipe, describe() + ": stall"};
    if (status == -ESHUTDOWN || status == -ENODEV) return {ErrorCode::kNoDevice, describe() + ": device gone"};
    if (status != 0) return {ErrorCode::kIo, describe() + ": status " + std::to_string(status)};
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
