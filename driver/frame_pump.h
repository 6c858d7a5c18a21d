// FramePump: feeds a Transport from a producer that may outrun it. At most one frame is
// in flight; a frame submitted while another is being sent waits, and a newer one replaces
// it (coalesced), its damage merged, so a slow display shows the latest picture instead of
// a growing backlog. Every submitted frame gets an outcome: delivered, an error, or
// "coalesced into frame N" — nothing is dropped silently.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "driver/transport.h"

namespace phosphor {

struct PumpOutcome {
  uint64_t sequence = 0;
  Status status;                  // of the push that carried this frame
  uint64_t coalesced_into = 0;    // nonzero: this frame was replaced by that newer one
  Rect damage;                    // what the push was asked to send (empty: nothing changed)
};

struct PumpStats {
  uint64_t submitted = 0;
  uint64_t pushed = 0;
  uint64_t delivered = 0;
  uint64_t coalesced = 0;
  uint64_t unchanged = 0;
  uint64_t failed = 0;
};

class FramePump {
 public:
  explicit FramePump(Transport& transport);
  ~FramePump();  // sends what is in flight and waiting, then stops
  FramePump(const FramePump&) = delete;
  FramePump& operator=(const FramePump&) = delete;

  // Queues `frame` (the display's size); returns its sequence number, 1, 2, … Damage is
  // the change from the previously submitted frame (the first frame is sent whole).
  uint64_t submit(LevelFrame frame);
  // Blocks until every submitted frame has an outcome.
  void drain();
  // Outcomes so far, oldest first; taken ones are not returned again.
  std::vector<PumpOutcome> take_outcomes();
  PumpStats stats() const;

 private:
  struct Job {
    uint64_t sequence = 0;
    LevelFrame frame;
    Rect damage;
    std::vector<uint64_t> replaced;  // sequences this job absorbed
  };
  void run();

  Transport& transport_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::optional<Job> waiting_;
  bool busy_ = false;
  bool stopping_ = false;
  uint64_t next_sequence_ = 1;
  std::optional<LevelFrame> last_submitted_;
  std::vector<PumpOutcome> outcomes_;
  PumpStats stats_;
  std::thread worker_;
};

}  // namespace phosphor
