#include "driver/frame_pump.h"

#include <algorithm>

namespace phosphor {

namespace {
Rect merge(const Rect& a, const Rect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}
}  // namespace

FramePump::FramePump(Transport& transport) : transport_(transport), worker_([this] { run(); }) {}

FramePump::~FramePump() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

uint64_t FramePump::submit(LevelFrame frame) {
  std::lock_guard lock(mutex_);
  const uint64_t seq = next_sequence_++;
  ++stats_.submitted;
  Rect damage{0, 0, frame.width(), frame.height()};
  if (last_submitted_) {
    const std::optional<Rect> d = phosphor::damage(*last_submitted_, frame);
    damage = d.value_or(Rect{});
  }
  last_submitted_ = frame;
  if (waiting_) {
    // The waiting frame never reaches the display: the new one carries its damage too.
    waiting_->replaced.push_back(waiting_->sequence);
    waiting_->sequence = seq;
    waiting_->frame = std::move(frame);
    waiting_->damage = merge(waiting_->damage, damage);
  } else {
    waiting_ = Job{seq, std::move(frame), damage, {}};
  }
  wake_.notify_one();
  return seq;
}

void FramePump::drain() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !waiting_ && !busy_; });
}

std::vector<PumpOutcome> FramePump::take_outcomes() {
  std::lock_guard lock(mutex_);
  std::vector<PumpOutcome> out;
  out.swap(outcomes_);
  return out;
}

PumpStats FramePump::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void FramePump::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return waiting_ || stopping_; });
    if (!waiting_) return;  // stopping with nothing left
    Job job = std::move(*waiting_);
    waiting_.reset();
    busy_ = true;
    lock.unlock();
    const Status status = transport_.push(job.frame, job.damage);
    lock.lock();
    busy_ = false;
    ++stats_.pushed;
    for (uint64_t r : job.replaced) {
      outcomes_.push_back({r, status, job.sequence, {}});
      ++stats_.coalesced;
    }
    outcomes_.push_back({job.sequence, status, 0, job.damage});
    if (!status.ok()) {
      ++stats_.failed;
    } else if (job.damage.empty()) {
      ++stats_.unchanged;
    } else {
      ++stats_.delivered;
    }
    if (!waiting_) idle_.notify_all();
  }
}

}  // namespace phosphor
