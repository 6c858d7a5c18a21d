#include "sim/bridge/usbip_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <list>
#include <algorithm>
#include <array>

#include "driver/protocol/usbip.h"

namespace phosphor::sim::bridge {

namespace {

// Bound on one transfer's buffer: the largest GUD strip the host may send (64 MiB) plus
// room; anything larger is a broken client and ends the connection before allocating.
constexpr uint32_t kMaxTransferLength = 80u * 1024 * 1024;
constexpr int kInPollMs = 5;

using usbip::read_exact;
using usbip::send_all;

std::vector<usbip::InterfaceRecord> interfaces_of(const std::vector<uint8_t>& c) {
  std::vector<usbip::InterfaceRecord> out;
  for (size_t at = 0; at + 2 <= c.size();) {
    const size_t len = c[at];
    if (len < 2 || at + len > c.size()) break;
    if (c[at + 1] == 4 && len >= 9) out.push_back({c[at + 5], c[at + 6], c[at + 7]});
    at += len;
  }
  return out;
}

// A submitted transfer waiting for the device.
struct Held {
  uint32_t seqnum;
  uint8_t endpoint;  // with the direction bit
  uint32_t length;
};

}  // namespace

std::vector<uint8_t> usbip_device_record(const usb::Descriptors& d, usb::Speed speed, const std::string& busid) {
  usbip::DeviceRecord r;
  r.path = "/sys/devices/phosphor/usb1/" + busid;
  r.busid = busid;
  r.busnum = 1;
  r.devnum = 2;
  r.speed = speed == usb::Speed::kHigh ? 3 : 2;  // USB_SPEED_HIGH / USB_SPEED_FULL
  r.vendor = d.vendor_id();
  r.product = d.product_id();
  r.bcd_device = d.bcd_device();
  r.device_class = d.device.size() > 6 ? d.device[4] : 0;
  r.device_subclass = d.device.size() > 6 ? d.device[5] : 0;
  r.device_protocol = d.device.size() > 6 ? d.device[6] : 0;
  r.configuration_value = d.configuration_value();
  r.num_configurations = d.device.size() > 17 ? d.device[17] : 1;
  r.num_interfaces = d.interface_count();
  std::vector<uint8_t> out;
  usbip::append(out, r);
  return out;
}

UsbipServer::UsbipServer(std::shared_ptr<usb::UsbDevice> device, UsbipServerOptions options)
    : device_(std::move(device)), options_(std::move(options)) {}

UsbipServer::~UsbipServer() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
  for (int fd : wake_fds_) {
    if (fd >= 0) ::close(fd);
  }
}

UsbipServerStats UsbipServer::stats() const {
  std::lock_guard lock(stats_mutex_);
  return stats_;
}

Status UsbipServer::listen() {
  if (::pipe(wake_fds_) != 0) return {ErrorCode::kIo, std::string("pipe: ") + std::strerror(errno)};
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) return {ErrorCode::kIo, std::string("socket: ") + std::strerror(errno)};
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(options_.port));
  if (::inet_pton(AF_INET, options_.bind_address.c_str(), &a.sin_addr) != 1) {
    return {ErrorCode::kInvalidInput, "bind address '" + options_.bind_address + "' is not an IPv4 address"};
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    return {e == EADDRINUSE ? ErrorCode::kBusy : e == EACCES ? ErrorCode::kAccess : ErrorCode::kIo,
            "bind " + options_.bind_address + ":" + std::to_string(options_.port) + ": " + std::strerror(e) +
                (e == EADDRINUSE ? " (another USB/IP server, e.g. usbipd, uses it; pick --port)" : "")};
  }
  if (::listen(listen_fd_, 1) != 0) return {ErrorCode::kIo, std::string("listen: ") + std::strerror(errno)};
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  return Status::Ok();
}

void UsbipServer::stop() {
  stopping_ = true;
  if (wake_fds_[1] >= 0) {
    const char c = 1;
    (void)!::write(wake_fds_[1], &c, 1);
  }
}

Status UsbipServer::serve(bool once) {
  if (listen_fd_ < 0) return {ErrorCode::kInternal, "UsbipServer::serve before listen"};
  while (!stopping_) {
    pollfd fds[2] = {{listen_fd_, POLLIN, 0}, {wake_fds_[0], POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return {ErrorCode::kIo, std::string("poll: ") + std::strerror(errno)};
    }
    if (fds[1].revents) break;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.connections;
    }
    bool imported = false;
    const Status s = serve_client(fd, imported);
    ::close(fd);
    if (!s.ok()) return s;
    if (once && imported) break;
  }
  return Status::Ok();
}

Status UsbipServer::serve_client(int fd, bool& imported) {
  const usb::Descriptors& d = device_->descriptors();
  // Operation phase: device list and import requests.
  while (!imported) {
    uint8_t op[usbip::kOpHeaderSize];
    if (!read_exact(fd, op, sizeof op)) return Status::Ok();  // the client went away
    const uint16_t code = usbip::parse_op_header(op).code;
    if (code == usbip::kOpReqDevlist) {
      std::vector<uint8_t> rep;
      usbip::append(rep, usbip::OpHeader{usbip::kProtocolVersion, usbip::kOpRepDevlist, 0});
      usbip::append_device_count(rep, 1);
      const auto record = usbip_device_record(d, device_->speed(), options_.busid);
      rep.insert(rep.end(), record.begin(), record.end());
      for (const usbip::InterfaceRecord& i : interfaces_of(d.configuration)) usbip::append(rep, i);
      if (!send_all(fd, rep)) return Status::Ok();
    } else if (code == usbip::kOpReqImport) {
      char busid[usbip::kBusidSize];
      if (!read_exact(fd, busid, sizeof busid)) return Status::Ok();
      busid[sizeof busid - 1] = 0;
      const bool match = options_.busid == busid;
      std::vector<uint8_t> rep;
      usbip::append(rep, usbip::OpHeader{usbip::kProtocolVersion, usbip::kOpRepImport, match ? 0u : 1u});
      if (match) {
        const auto record = usbip_device_record(d, device_->speed(), options_.busid);
        rep.insert(rep.end(), record.begin(), record.end());
      }
      if (!send_all(fd, rep)) return Status::Ok();
      if (!match) return Status::Ok();
      imported = true;
      std::lock_guard lock(stats_mutex_);
      ++stats_.imports;
    } else {
      return Status::Ok();  // not a USB/IP client: drop it
    }
  }
  {
    std::lock_guard lock(device_mutex_);
    device_->on_reset();  // attached: the host enumerates a freshly plugged device
  }

  std::list<Held> held;
  std::vector<uint8_t> data;
  auto reply = [&](uint32_t seqnum, int status, const std::vector<uint8_t>& in_data, uint32_t actual) {
    usbip::RetSubmit h;
    h.basic.seqnum = seqnum;
    h.status = status;
    h.actual_length = actual;
    std::vector<uint8_t> r;
    r.reserve(usbip::kHeaderSize + in_data.size());
    usbip::append(r, h);
    r.insert(r.end(), in_data.begin(), in_data.end());
    return send_all(fd, r);
  };

  for (;;) {
    const bool polling_in = std::any_of(held.begin(), held.end(), [](const Held& h) { return (h.endpoint & 0x80) && (h.endpoint & 0x7f); });
    pollfd fds[2] = {{fd, POLLIN, 0}, {wake_fds_[0], POLLIN, 0}};
    const int n = ::poll(fds, 2, polling_in ? kInPollMs : -1);
    if (n < 0 && errno != EINTR) return {ErrorCode::kIo, std::string("poll: ") + std::strerror(errno)};
    if (fds[1].revents) return Status::Ok();
    if (n == 0) {
      // Offer held IN transfers to the device again (interrupt polling).
      for (auto it = held.begin(); it != held.end();) {
        if (!(it->endpoint & 0x80) || !(it->endpoint & 0x7f)) {
          ++it;
          continue;
        }
        usb::BulkResult r;
        {
          std::lock_guard lock(device_mutex_);
          r = device_->transfer_in(it->endpoint, it->length);
        }
        if (r.status == usb::TransferStatus::kNoResponse) {
          ++it;
          continue;
        }
        if (r.data.size() > it->length) r.data.resize(it->length);
        const int status = r.status == usb::TransferStatus::kOk ? 0 : r.status == usb::TransferStatus::kStall ? -EPIPE : -ESHUTDOWN;
        if (!reply(it->seqnum, status, status == 0 ? r.data : std::vector<uint8_t>{},
                   status == 0 ? static_cast<uint32_t>(r.data.size()) : 0)) {
          return Status::Ok();
        }
        it = held.erase(it);
      }
      continue;
    }
    uint8_t h[usbip::kHeaderSize];
    if (!read_exact(fd, h, sizeof h)) return Status::Ok();  // detached
    const usbip::BasicHeader basic = usbip::parse_basic(h);
    const uint32_t seqnum = basic.seqnum, ep = basic.ep;
    if (basic.command == usbip::kCmdUnlink) {
      const uint32_t victim = usbip::parse_cmd_unlink(h).unlink_seqnum;
      int status = 0;
      for (auto it = held.begin(); it != held.end(); ++it) {
        if (it->seqnum == victim) {
          held.erase(it);
          status = -ECONNRESET;
          break;
        }
      }
      {
        std::lock_guard lock(stats_mutex_);
        ++stats_.unlinks;
      }
      usbip::RetUnlink r;
      r.basic.seqnum = seqnum;
      r.status = status;
      std::vector<uint8_t> bytes;
      usbip::append(bytes, r);
      if (!send_all(fd, bytes)) return Status::Ok();
      continue;
    }
    if (basic.command != usbip::kCmdSubmit || ep > 15) return Status::Ok();  // protocol violation: drop the client
    const usbip::CmdSubmit submit = usbip::parse_cmd_submit(h);
    const uint32_t length = submit.transfer_buffer_length;
    const uint32_t packets = submit.number_of_packets;
    if (length > kMaxTransferLength || (packets != 0 && packets != usbip::kNotIsochronous)) {
      return Status::Ok();  // oversized or isochronous: no simulated device takes either
    }
    const bool in = basic.direction == usbip::kDirIn;
    data.assign(in ? 0 : length, 0);
    if (!in && length && !read_exact(fd, data.data(), length)) return Status::Ok();
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.submits;
      stats_.bytes_out += in ? 0 : length;
    }

    int status = 0;
    std::vector<uint8_t> in_data;
    uint32_t actual = 0;
    bool answered = true, vanished = false;
    {
      std::lock_guard lock(device_mutex_);
      if (ep == 0) {
        const usb::SetupPacket setup = usb::SetupPacket::parse(submit.setup);
        const size_t room = std::min<size_t>(setup.length, length);
        usb::ControlResult r = device_->control(setup, in ? std::span<const uint8_t>{} : std::span<const uint8_t>(data.data(), std::min<size_t>(room, data.size())));
        answered = r.status != usb::TransferStatus::kNoResponse;
        vanished = r.status == usb::TransferStatus::kDisconnected;
        status = r.status == usb::TransferStatus::kOk ? 0 : r.status == usb::TransferStatus::kStall ? -EPIPE : -ESHUTDOWN;
        if (status == 0) {
          if (in) {
            in_data = std::move(r.data);
            if (in_data.size() > room) in_data.resize(room);
            actual = static_cast<uint32_t>(in_data.size());
          } else {
            actual = length;
          }
        }
      } else if (in) {
        usb::BulkResult r = device_->transfer_in(static_cast<uint8_t>(ep | 0x80), length);
        answered = r.status != usb::TransferStatus::kNoResponse;
        vanished = r.status == usb::TransferStatus::kDisconnected;
        status = r.status == usb::TransferStatus::kOk ? 0 : r.status == usb::TransferStatus::kStall ? -EPIPE : -ESHUTDOWN;
        if (status == 0) {
          in_data = std::move(r.data);
          if (in_data.size() > length) {
            in_data.resize(length);
            status = -EOVERFLOW;
          }
          actual = static_cast<uint32_t>(in_data.size());
        }
      } else {
        usb::BulkResult r = device_->transfer_out(static_cast<uint8_t>(ep), data);
        answered = r.status != usb::TransferStatus::kNoResponse;
        vanished = r.status == usb::TransferStatus::kDisconnected;
        status = r.status == usb::TransferStatus::kOk ? 0 : r.status == usb::TransferStatus::kStall ? -EPIPE : -ESHUTDOWN;
        actual = status == 0 ? static_cast<uint32_t>(std::min<size_t>(r.actual, length)) : 0;
      }
      if (on_transfer_) on_transfer_();
    }
    if (!answered) {
      held.push_back({seqnum, static_cast<uint8_t>(ep | (in ? 0x80 : 0)), length});
      continue;
    }
    if (!reply(seqnum, status, in_data, actual)) return Status::Ok();
    if (vanished) return Status::Ok();  // a simulated unplug: the connection drops as a cable would
  }
}

}  // namespace phosphor::sim::bridge
