// FaultInjector: wraps any simulated USB device and makes chosen transfers misbehave the
// way broken or hostile hardware does — stall, never answer (the host times out), vanish
// mid-transfer, answer short, or answer with bytes of the test's choosing (malformed or
// oversized descriptors). Works through every bridge, since it is itself a UsbDevice.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "sim/usb/usb_device.h"

namespace phosphor::sim::usb {

struct Fault {
  enum class Kind {
    kStall,         // the endpoint stalls
    kNoResponse,    // the device NAKs forever: the host's timeout fires
    kDisconnect,    // the device disappears during this transfer
    kShort,         // control IN reply / bulk OUT acceptance cut to `length` bytes
    kReplaceReply,  // control IN answered with `reply` instead (may exceed wLength: a bridge truncates)
  };
  Kind kind = Kind::kStall;
  // Which transfers: a control request by bRequest (any type), or bulk/interrupt OUT.
  std::optional<uint8_t> request;
  bool bulk_out = false;
  int skip = 0;    // let this many matching transfers pass first
  int count = 1;   // then misbehave this many times (-1: forever)
  size_t length = 0;
  std::vector<uint8_t> reply;

  // Builders: Fault::on_control(kStall, 0x60).times(-1), Fault::on_bulk(kShort).length_of(100).
  static Fault on_control(Kind kind, uint8_t request) {
    Fault f;
    f.kind = kind;
    f.request = request;
    return f;
  }
  static Fault on_bulk(Kind kind) {
    Fault f;
    f.kind = kind;
    f.bulk_out = true;
    return f;
  }
  Fault& after(int passes) { skip = passes; return *this; }
  Fault& times(int n) { count = n; return *this; }
  Fault& length_of(size_t n) { length = n; return *this; }
  Fault& replying(std::vector<uint8_t> bytes) { reply = std::move(bytes); return *this; }
};

class FaultInjector : public UsbDevice {
 public:
  explicit FaultInjector(std::shared_ptr<UsbDevice> inner) : inner_(std::move(inner)) {}

  void add(Fault fault) { faults_.push_back(std::move(fault)); }
  void clear() { faults_.clear(); }
  int triggered() const { return triggered_; }
  UsbDevice& inner() { return *inner_; }

  const Descriptors& descriptors() const override { return inner_->descriptors(); }
  Speed speed() const override { return inner_->speed(); }
  ControlResult control(const SetupPacket& setup, std::span<const uint8_t> out) override;
  BulkResult transfer_out(uint8_t endpoint, std::span<const uint8_t> data) override;
  BulkResult transfer_in(uint8_t endpoint, size_t max_length) override {
    return inner_->transfer_in(endpoint, max_length);
  }
  void on_reset() override { inner_->on_reset(); }

 private:
  Fault* match(bool bulk, uint8_t request);

  std::shared_ptr<UsbDevice> inner_;
  std::vector<Fault> faults_;
  int triggered_ = 0;
};

}  // namespace phosphor::sim::usb
