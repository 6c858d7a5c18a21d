#include "sim/gud/gud_display.h"

#include <lz4.h>

#include <algorithm>

#include "driver/encode.h"
#include "driver/protocol/gud_pixels.h"

namespace phosphor::sim::gud_sim {

namespace {
bool is_connector_request(uint8_t request) {
  return request >= gud::kReqGetConnectorProperties && request <= gud::kReqGetConnectorEdid;
}
}  // namespace

GudDisplay::GudDisplay(GudDisplayConfig config)
    : config_(std::move(config)), model_(config_.spec),
      levels_(config_.spec.width, config_.spec.height, config_.spec.channels()) {
  for (int c = 0; c < config_.spec.channels(); ++c) channel_levels_.push_back(config_.spec.channel_levels(c).levels());
  if (config_.formats.empty() && config_.spec.is_colour()) {
    // The narrowest colour format whose fields hold every component's levels.
    for (uint8_t f : {gud::kFormatXrgb1111, gud::kFormatRgb332, gud::kFormatRgb565, gud::kFormatXrgb8888}) {
      const gud::ColourFields fields = *gud::colour_fields(f);
      bool holds = true;
      for (int c = 0; c < 3; ++c) holds = holds && (1 << fields.bits[c]) >= channel_levels_[c];
      if (holds) {
        config_.formats = {f};
        break;
      }
    }
  } else if (config_.formats.empty()) {
    config_.formats = {config_.spec.level_count() == 2 ? gud::kFormatR1 : gud::kFormatR8};
  }
  if (config_.max_buffer_size == 0) {
    size_t widest = 0;
    for (uint8_t f : config_.formats) {
      widest = std::max(widest, gud::format_pitch(f, static_cast<uint32_t>(config_.spec.width)));
    }
    config_.max_buffer_size = static_cast<uint32_t>(widest * static_cast<size_t>(config_.spec.height));
  }
}

gud::DisplayDescriptor GudDisplay::descriptor() const {
  gud::DisplayDescriptor d;
  d.flags = config_.flags;
  d.compression = config_.lz4 ? gud::kCompressionLz4 : 0;
  d.max_buffer_size = config_.max_buffer_size;
  d.min_width = d.max_width = static_cast<uint32_t>(config_.spec.width);
  d.min_height = d.max_height = static_cast<uint32_t>(config_.spec.height);
  return d;
}

const DisplayModel& GudDisplay::model() {
  if (model_dirty_) {
    model_.load_framebuffer(encode(config_.spec, levels_));
    model_dirty_ = false;
  }
  return model_;
}

void GudDisplay::fail_next(uint8_t request, uint8_t status, int count) {
  fail_request_ = request;
  fail_status_ = status;
  fail_count_ = count;
}

void GudDisplay::reset() {
  status_ = gud::kStatusOk;
  controller_enabled_ = display_enabled_ = false;
  checked_.reset();
  committed_.reset();
  armed_.reset();
  bulk_.clear();
}

usb::ControlResult GudDisplay::reply(const usb::SetupPacket& setup, std::vector<uint8_t> data) {
  status_ = gud::kStatusOk;
  if (data.size() > setup.length) data.resize(setup.length);
  return usb::ControlResult::ok(std::move(data));
}

// A failed request: the status is kept for GET_STATUS. A device with STATUS_ON_SET cannot
// stall a control OUT after its data stage (the Linux gadget), so it reports only through
// GET_STATUS; everything else stalls.
usb::ControlResult GudDisplay::fail(const usb::SetupPacket& setup, uint8_t status) {
  status_ = status;
  ++stats_.rejected;
  if (!setup.device_to_host() && (config_.flags & gud::kDisplayFlagStatusOnSet)) {
    return usb::ControlResult::ok();
  }
  return usb::ControlResult::stall();
}

uint8_t GudDisplay::committed_format() const { return committed_ ? committed_->format : 0; }

usb::ControlResult GudDisplay::control(const usb::SetupPacket& setup, std::span<const uint8_t> out) {
  ++stats_.control_requests;
  if (setup.type() != usb::kRequestTypeVendor || setup.recipient() != 1) {
    return fail(setup, gud::kStatusRequestNotSupported);
  }
  if (setup.request == gud::kReqGetStatus) {
    // Answers about the previous request and leaves the status as it is.
    return usb::ControlResult::ok(std::vector<uint8_t>{status_});
  }
  if (fail_count_ > 0 && setup.request == fail_request_) {
    --fail_count_;
    return fail(setup, fail_status_);
  }
  if (!is_connector_request(setup.request) && setup.value != 0) {
    return fail(setup, gud::kStatusProtocolError);
  }
  if (setup.device_to_host() && setup.length == 0) return fail(setup, gud::kStatusProtocolError);
  if (is_connector_request(setup.request) && setup.value != 0) {
    return fail(setup, gud::kStatusInvalidParameter);  // one connector: index 0
  }

  switch (setup.request) {
    case gud::kReqGetDescriptor:
      return reply(setup, descriptor().serialize());
    case gud::kReqGetFormats:
      return reply(setup, config_.formats);
    case gud::kReqGetProperties: {
      std::vector<uint8_t> bytes;
      for (const auto& p : config_.plane_properties) {
        auto b = gud::serialize(p);
        bytes.insert(bytes.end(), b.begin(), b.end());
      }
      return reply(setup, bytes);
    }
    case gud::kReqGetConnectors:
      return reply(setup, gud::serialize(gud::ConnectorDescriptor{gud::kConnectorPanel, 0}));
    case gud::kReqGetConnectorProperties: {
      std::vector<uint8_t> bytes;
      for (const auto& p : config_.connector_properties) {
        auto b = gud::serialize(p);
        bytes.insert(bytes.end(), b.begin(), b.end());
      }
      return reply(setup, bytes);
    }
    case gud::kReqGetConnectorStatus:
      return reply(setup, {gud::kConnectorStatusConnected});
    case gud::kReqGetConnectorModes:
      return reply(setup, gud::serialize(gud::DisplayMode::native(
                              static_cast<uint16_t>(config_.spec.width),
                              static_cast<uint16_t>(config_.spec.height))));
    case gud::kReqSetConnectorForceDetect:
      status_ = gud::kStatusOk;
      return usb::ControlResult::ok();
    case gud::kReqSetStateCheck:
      return state_check(setup, out);
    case gud::kReqSetStateCommit:
      if (!checked_) return fail(setup, gud::kStatusProtocolError);
      committed_ = checked_;
      ++stats_.state_commits;
      status_ = gud::kStatusOk;
      if (config_.flags & gud::kDisplayFlagFullUpdate) arm_full_frame();
      return usb::ControlResult::ok();
    case gud::kReqSetControllerEnable:
    case gud::kReqSetDisplayEnable: {
      if (out.size() != 1 || out[0] > 1) return fail(setup, gud::kStatusInvalidParameter);
      (setup.request == gud::kReqSetControllerEnable ? controller_enabled_ : display_enabled_) = out[0] != 0;
      status_ = gud::kStatusOk;
      return usb::ControlResult::ok();
    }
    case gud::kReqSetBuffer:
      return set_buffer(setup, out);
    default:
      return fail(setup, gud::kStatusRequestNotSupported);  // EDID, TV modes: not offered
  }
}

usb::ControlResult GudDisplay::state_check(const usb::SetupPacket& setup, std::span<const uint8_t> out) {
  auto state = gud::parse_state(out);
  if (!state) return fail(setup, gud::kStatusProtocolError);
  const gud::DisplayMode native = gud::DisplayMode::native(static_cast<uint16_t>(config_.spec.width),
                                                           static_cast<uint16_t>(config_.spec.height));
  if (state->mode.hdisplay != native.hdisplay || state->mode.vdisplay != native.vdisplay ||
      state->connector != 0 ||
      std::find(config_.formats.begin(), config_.formats.end(), state->format) == config_.formats.end() ||
      gud::is_colour_format(state->format) != config_.spec.is_colour()) {
    return fail(setup, gud::kStatusInvalidParameter);  // a colour panel shows colour formats only, grey grey
  }
  for (const gud::Property& p : state->properties) {
    const bool known =
        std::any_of(config_.connector_properties.begin(), config_.connector_properties.end(),
                    [&](const gud::Property& q) { return q.prop == p.prop; }) ||
        std::any_of(config_.plane_properties.begin(), config_.plane_properties.end(),
                    [&](const gud::Property& q) { return q.prop == p.prop; });
    if (!known) return fail(setup, gud::kStatusInvalidParameter);
    if (p.prop == gud::kPropBacklightBrightness && p.val > 100) return fail(setup, gud::kStatusInvalidParameter);
    if (p.prop == gud::kPropRotation && p.val != gud::kRotation0) return fail(setup, gud::kStatusInvalidParameter);
  }
  checked_ = std::move(state);
  status_ = gud::kStatusOk;
  return usb::ControlResult::ok();
}

usb::ControlResult GudDisplay::set_buffer(const usb::SetupPacket& setup, std::span<const uint8_t> out) {
  auto sb = gud::parse_set_buffer(out);
  if (!sb) return fail(setup, gud::kStatusProtocolError);
  if (!committed_ || !controller_enabled_) return fail(setup, gud::kStatusProtocolError);
  const uint64_t right = uint64_t{sb->x} + sb->width, bottom = uint64_t{sb->y} + sb->height;
  const uint8_t format = committed_format();
  if (sb->width == 0 || sb->height == 0 || right > static_cast<uint64_t>(config_.spec.width) ||
      bottom > static_cast<uint64_t>(config_.spec.height) ||
      sb->length != gud::format_pitch(format, sb->width) * sb->height ||
      sb->length > config_.max_buffer_size) {
    return fail(setup, gud::kStatusInvalidParameter);
  }
  if (sb->compression != 0) {
    if (sb->compression != gud::kCompressionLz4 || !config_.lz4 || sb->compressed_length == 0 ||
        sb->compressed_length > config_.max_buffer_size) {
      return fail(setup, gud::kStatusInvalidParameter);
    }
  }
  ++stats_.set_buffers;
  armed_ = *sb;
  last_set_buffer_ = *sb;
  bulk_.clear();
  status_ = gud::kStatusOk;
  return usb::ControlResult::ok();
}

void GudDisplay::arm_full_frame() {
  gud::SetBuffer sb;
  sb.width = static_cast<uint32_t>(config_.spec.width);
  sb.height = static_cast<uint32_t>(config_.spec.height);
  sb.length = static_cast<uint32_t>(gud::format_pitch(committed_format(), sb.width) * sb.height);
  armed_ = sb;
  bulk_.clear();
}

usb::BulkResult GudDisplay::bulk_out(std::span<const uint8_t> data) {
  stats_.bulk_bytes += data.size();
  if (!armed_) {
    status_ = gud::kStatusProtocolError;  // pixels nobody announced
    ++stats_.rejected;
    return {usb::TransferStatus::kStall, 0, {}};
  }
  const size_t expected = armed_->compression ? armed_->compressed_length : armed_->length;
  if (bulk_.size() + data.size() > expected) {
    status_ = gud::kStatusProtocolError;
    ++stats_.rejected;
    armed_.reset();
    bulk_.clear();
    return {usb::TransferStatus::kStall, 0, {}};
  }
  bulk_.insert(bulk_.end(), data.begin(), data.end());
  if (bulk_.size() == expected) finish_strip();
  return {usb::TransferStatus::kOk, data.size(), {}};
}

void GudDisplay::finish_strip() {
  const gud::SetBuffer sb = *armed_;
  std::span<const uint8_t> pixels(bulk_);
  if (sb.compression) {
    decompressed_.resize(sb.length);
    const int n = LZ4_decompress_safe(reinterpret_cast<const char*>(bulk_.data()),
                                      reinterpret_cast<char*>(decompressed_.data()),
                                      static_cast<int>(bulk_.size()), static_cast<int>(sb.length));
    if (n != static_cast<int>(sb.length)) {
      status_ = gud::kStatusProtocolError;
      ++stats_.rejected;
      armed_.reset();
      bulk_.clear();
      return;
    }
    pixels = decompressed_;
    ++stats_.lz4_strips;
  }
  const Rect rect{static_cast<int>(sb.x), static_cast<int>(sb.y), static_cast<int>(sb.width),
                  static_cast<int>(sb.height)};
  gud::unpack_rect(pixels, channel_levels_, rect, committed_format(), levels_);
  model_dirty_ = true;
  ++stats_.strips_completed;
  bulk_.clear();
  // With FULL_UPDATE the device re-arms for the next whole frame; otherwise the next strip
  // needs its own SET_BUFFER.
  if (config_.flags & gud::kDisplayFlagFullUpdate) {
    arm_full_frame();
  } else {
    armed_.reset();
  }
}

GudUsbDevice::GudUsbDevice(GudDisplayConfig config) : display_(std::move(config)) {
  const GudDisplayConfig& c = display_.config();
  usb::DescriptorBuilder b(c.vendor_id, c.product_id, 0x0100);
  b.strings(c.manufacturer, c.product.empty() ? "phosphor GUD " + c.spec.name : c.product, c.serial);
  usb::DescriptorBuilder::Interface i;
  i.interface_class = gud::kInterfaceClass;
  i.endpoints = {{c.bulk_endpoint, 2, 512}};
  b.add_interface(i);
  descriptors_ = b.build();
}

usb::ControlResult GudUsbDevice::on_control(const usb::SetupPacket& setup, std::span<const uint8_t> out) {
  if (setup.type() != usb::kRequestTypeVendor) return usb::ControlResult::stall();
  return display_.control(setup, out);
}

usb::BulkResult GudUsbDevice::transfer_out(uint8_t endpoint, std::span<const uint8_t> data) {
  if (endpoint != display_.config().bulk_endpoint) return {usb::TransferStatus::kStall, 0, {}};
  return display_.bulk_out(data);
}

}  // namespace phosphor::sim::gud_sim
