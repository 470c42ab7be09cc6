#include "app/frame_timer.h"

namespace mfem::app {

FrameTimer::FrameTimer() {
  for (gl::Query& q : queries_) q = gl::Query(GL_TIME_ELAPSED);
}

void FrameTimer::begin() {
  lastMs();
  if (pending_[next_]) return;  // the oldest query is still in flight: skip timing this frame
  glBeginQuery(GL_TIME_ELAPSED, queries_[next_].id());
}

void FrameTimer::end() {
  if (pending_[next_]) return;
  glEndQuery(GL_TIME_ELAPSED);
  pending_[next_] = true;
  next_ = (next_ + 1) % kRing;
}

std::optional<double> FrameTimer::lastMs() {
  for (int k = 0; k < kRing; ++k) {
    const int i = (next_ + k) % kRing;  // oldest first, so last_ ends at the newest result
    if (pending_[i] && queries_[i].available()) {
      last_ = double(queries_[i].result()) * 1e-6;
      pending_[i] = false;
    }
  }
  return last_;
}

}  // namespace mfem::app
