// GudTransport: the `usb` Transport — frames to a GUD display over a UsbLink. It keeps
// the latest frame and the damage not yet delivered, so that
//   * an unchanged frame (empty damage) sends nothing,
//   * a failed flush keeps its damage and is retried once with SET_BUFFER re-sent
//     (gud_pipe.c's prev_flush_failed), except after an unplug or a protocol error,
//   * after a hot-unplug the next push finds the display again (same VID:PID, any bus
//     address), redoes probe and modeset, and replays the latest frame in full.
// push() is synchronous; driver/frame_pump.h adds "one frame in flight, later ones coalesced".
#pragma once

#include <memory>
#include <optional>

#include "driver/transport.h"
#include "driver/usb/gud_host.h"

namespace phosphor::usb {

struct GudTransportOptions {
  // The display behind the device (levels, storage) when the caller knows it; its size
  // must match the device's mode. Without it: R1 → bilevel, otherwise 256 levels on R8.
  std::optional<DisplaySpec> display;
  GudTimeouts timeouts;
  bool allow_lz4 = true;
  std::string scheme = "usb";  // name() prefix: "usb", or "sim" for the in-process link
  std::string name;            // name() itself when set; else "<scheme>:VID:PID"
};

struct GudTransportStats {
  uint64_t pushes = 0;
  uint64_t delivered = 0;
  uint64_t unchanged = 0;   // pushes with nothing to send
  uint64_t failed = 0;
  uint64_t retries = 0;
  uint64_t reconnects = 0;  // successful re-probes after an unplug
  uint64_t replays = 0;     // full-frame replays after a reconnect
  FlushStats flush;
};

class GudTransport : public Transport {
 public:
  GudTransport(LinkOpener opener, GudTransportOptions options);
  ~GudTransport() override;

  // Finds, probes and enables the display; push() calls it when not connected.
  Status connect();
  bool connected() const { return link_ != nullptr; }

  std::string name() const override;
  const DisplaySpec& display() const override { return display_; }
  Status push(const LevelFrame& frame, const Rect& damage) override;

  const GudDeviceInfo& info() const { return info_; }
  uint8_t format() const { return format_; }
  const GudTransportStats& stats() const { return stats_; }

 private:
  Status connect_one(std::unique_ptr<UsbLink> link);
  Status choose_format(const GudDeviceInfo& info, uint8_t& format, DisplaySpec& spec) const;
  void drop_link();

  LinkOpener opener_;
  GudTransportOptions options_;
  std::unique_ptr<UsbLink> link_;
  std::unique_ptr<GudHost> host_;
  GudDeviceInfo info_;
  uint8_t format_ = 0;
  DisplaySpec display_;
  std::string name_;
  bool ever_connected_ = false;
  bool needs_replay_ = false;
  bool prev_flush_failed_ = false;
  std::optional<LevelFrame> latest_;
  std::optional<Rect> pending_;  // damage of `latest_` not yet on the device
  GudTransportStats stats_;
};

// Smallest rectangle holding both (either may be empty).
Rect union_rect(const Rect& a, const Rect& b);

}  // namespace phosphor::usb
