#include "sim/core/watchdog_policy.h"

namespace mfem::sim {

void WatchdogPolicy::clean(bool candidateTaken) {
  if (candidateTaken) haveGood_ = true;
  if (cleanSinceRestore_ < kRepeatWindow) ++cleanSinceRestore_;
}

WatchdogPolicy::Restore WatchdogPolicy::flagged() {
  ++events_;
  const bool repeat = cleanSinceRestore_ < kRepeatWindow;
  cleanSinceRestore_ = 0;
  if (haveGood_ && !repeat) return Restore::Snapshot;
  haveGood_ = false;
  return Restore::Rest;
}

void WatchdogPolicy::forget() {
  checks_ = 0;
  cleanSinceRestore_ = kRepeatWindow;
  haveGood_ = false;
}

}  // namespace mfem::sim
