#include "driver/frame_pump.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

namespace phosphor {
namespace {

// A transport whose push blocks until the test opens the gate, to hold a frame in flight.
class GatedTransport : public Transport {
 public:
  std::string name() const override { return "gated"; }
  const DisplaySpec& display() const override { return spec_; }
  Status push(const LevelFrame& frame, const Rect& damage) override {
    std::unique_lock lock(mutex_);
    ++in_flight_;
    max_in_flight_ = std::max(max_in_flight_, in_flight_);
    started_.notify_all();
    gate_.wait(lock, [this] { return open_; });
    pushes_.push_back({frame.at(0, 0), damage});
    --in_flight_;
    return fail_ ? Status{ErrorCode::kBusy, "gated"} : Status::Ok();
  }
  void wait_started(int n) {
    std::unique_lock lock(mutex_);
    started_.wait(lock, [&] { return static_cast<int>(pushes_.size()) + in_flight_ >= n; });
  }
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    gate_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable gate_, started_;
  bool open_ = false;
  bool fail_ = false;
  int in_flight_ = 0, max_in_flight_ = 0;
  std::vector<std::pair<uint8_t, Rect>> pushes_;
  DisplaySpec spec_;
};

LevelFrame frame_with(uint8_t corner, int x = -1) {
  LevelFrame f(16, 8, 1, 0);
  f.at(0, 0) = corner;
  if (x >= 0) f.at(x, 7) = 1;
  return f;
}

TEST(FramePump, FramesSubmittedDuringAPushCoalesceIntoTheNewest) {
  GatedTransport t;
  FramePump pump(t);
  pump.submit(frame_with(1));  // 1: in flight
  t.wait_started(1);
  pump.submit(frame_with(2, 3));   // 2: waits
  pump.submit(frame_with(3, 10));  // 3: replaces 2
  pump.submit(frame_with(4, 12));  // 4: replaces 3
  t.open();
  pump.drain();
  ASSERT_EQ(t.pushes_.size(), 2u);
  EXPECT_EQ(t.max_in_flight_, 1);
  EXPECT_EQ(t.pushes_[0].first, 1);
  EXPECT_EQ(t.pushes_[1].first, 4);
  // The merged damage covers every change of the frames it replaced.
  EXPECT_EQ(t.pushes_[1].second, (Rect{0, 0, 13, 8}));
  const auto outcomes = pump.take_outcomes();
  ASSERT_EQ(outcomes.size(), 4u);
  int coalesced = 0;
  for (const auto& o : outcomes) {
    if (o.coalesced_into) {
      ++coalesced;
      EXPECT_EQ(o.coalesced_into, 4u);
    }
  }
  EXPECT_EQ(coalesced, 2);
  EXPECT_EQ(pump.stats().coalesced, 2u);
  EXPECT_EQ(pump.stats().delivered, 2u);
}

TEST(FramePump, ErrorsReachEveryFrameTheyConcern) {
  GatedTransport t;
  t.fail_ = true;
  t.open();
  FramePump pump(t);
  pump.submit(frame_with(1));
  pump.drain();
  const auto outcomes = pump.take_outcomes();
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].status.code, ErrorCode::kBusy);
  EXPECT_EQ(pump.stats().failed, 1u);
}

TEST(FramePump, AnUnchangedFrameIsPushedWithEmptyDamage) {
  GatedTransport t;
  t.open();
  FramePump pump(t);
  pump.submit(frame_with(1));
  pump.drain();
  pump.submit(frame_with(1));
  pump.drain();
  ASSERT_EQ(t.pushes_.size(), 2u);
  EXPECT_TRUE(t.pushes_[1].second.empty());
  EXPECT_EQ(pump.stats().unchanged, 1u);
}

}  // namespace
}  // namespace phosphor
