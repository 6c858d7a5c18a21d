#include "sim/usb/fault_injector.h"

namespace phosphor::sim::usb {

Fault* FaultInjector::match(bool bulk, uint8_t request) {
  for (Fault& f : faults_) {
    const bool hit = bulk ? f.bulk_out : (!f.bulk_out && f.request && *f.request == request);
    if (!hit || f.count == 0) continue;
    if (f.skip > 0) {
      --f.skip;
      continue;
    }
    if (f.count > 0) --f.count;
    ++triggered_;
    return &f;
  }
  return nullptr;
}

ControlResult FaultInjector::control(const SetupPacket& setup, std::span<const uint8_t> out) {
  // Standard requests (descriptors during enumeration) are never faulted by request code
  // alone unless asked for, so a GUD request 0x01 does not also break GET_STATUS(std).
  Fault* f = setup.type() == kRequestTypeStandard ? nullptr : match(false, setup.request);
  if (!f) return inner_->control(setup, out);
  switch (f->kind) {
    case Fault::Kind::kStall: return ControlResult::stall();
    case Fault::Kind::kNoResponse: return {TransferStatus::kNoResponse, {}};
    case Fault::Kind::kDisconnect: return {TransferStatus::kDisconnected, {}};
    case Fault::Kind::kReplaceReply: return ControlResult::ok(f->reply);
    case Fault::Kind::kShort: {
      ControlResult r = inner_->control(setup, out);
      if (r.data.size() > f->length) r.data.resize(f->length);
      return r;
    }
  }
  return inner_->control(setup, out);
}

BulkResult FaultInjector::transfer_out(uint8_t endpoint, std::span<const uint8_t> data) {
  Fault* f = match(true, 0);
  if (!f) return inner_->transfer_out(endpoint, data);
  switch (f->kind) {
    case Fault::Kind::kStall: return {TransferStatus::kStall, 0, {}};
    case Fault::Kind::kNoResponse: return {TransferStatus::kNoResponse, 0, {}};
    case Fault::Kind::kDisconnect: return {TransferStatus::kDisconnected, 0, {}};
    case Fault::Kind::kShort: {
      // The device takes only the first bytes; it sees exactly those.
      BulkResult r = inner_->transfer_out(endpoint, data.first(std::min(f->length, data.size())));
      return r;
    }
    case Fault::Kind::kReplaceReply: return inner_->transfer_out(endpoint, data);
  }
  return inner_->transfer_out(endpoint, data);
}

}  // namespace phosphor::sim::usb
