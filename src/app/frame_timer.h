#pragma once
// FrameTimer: GPU time of a span of GL commands (GL_TIME_ELAPSED) without stalls: a ring of
// queries, each read only once GL_QUERY_RESULT_AVAILABLE says so. lastMs() is the newest result
// that has arrived (a few frames old), nullopt before the first.
#include "gl/handles.h"

#include <array>
#include <optional>

namespace mfem::app {

class FrameTimer {
 public:
  FrameTimer();
  void begin();
  void end();
  std::optional<double> lastMs();  // collects every query that has become available

 private:
  static constexpr int kRing = 4;  // frames in flight before a query is reused
  std::array<gl::Query, kRing> queries_;
  std::array<bool, kRing> pending_{};
  int next_ = 0;
  std::optional<double> last_;
};

}  // namespace mfem::app
