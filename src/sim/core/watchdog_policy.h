#pragma once
// The bookkeeping both numerical watchdogs share (sim/cpu/state_watchdog.h on host memory,
// sim/gpu/watchdog.h on the GPU): which checks take a candidate snapshot, when a candidate becomes
// the last good snapshot, and what a flagged check restores.
//   - every kSnapshotInterval-th check takes a candidate; it becomes the last good snapshot when
//     that same check reads clean;
//   - a flagged check restores the last good snapshot, unless the previous restore was fewer than
//     kRepeatWindow checks ago: then the snapshot is on the bad trajectory too (a snapshot a few
//     frames before a runaway runs into it again frame after frame), so the body goes back to rest
//     and the snapshot is dropped.
#include <cstddef>

namespace mfem::sim {

class WatchdogPolicy {
 public:
  static constexpr int kSnapshotInterval = 8;                  // checks between candidate snapshots
  static constexpr int kRepeatWindow = 2 * kSnapshotInterval;  // checks

  enum class Restore { Snapshot, Rest };

  // A check is being issued: true when it should take a candidate snapshot.
  bool beginCheck() { return checks_++ % kSnapshotInterval == 0; }
  // The check read clean; candidateTaken = what beginCheck returned for it.
  void clean(bool candidateTaken);
  // The check was flagged: counts the event and says what to restore.
  Restore flagged();
  void forget();  // after a reset or a new precompute: no snapshot, counters restart (events kept)

  bool haveGood() const { return haveGood_; }
  std::size_t events() const { return events_; }

 private:
  int checks_ = 0;
  int cleanSinceRestore_ = kRepeatWindow;  // clean checks since the last restore
  bool haveGood_ = false;
  std::size_t events_ = 0;
};

}  // namespace mfem::sim
