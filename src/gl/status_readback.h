#pragma once
// StatusReadback: a few status words brought back from the GPU without ever waiting for it, the
// one kind of readback the frame loop allows (docs/DESIGN.md: watchdog flags, ranges for a legend).
// request() copies words of a GPU buffer into a persistently mapped, coherent buffer and fences the
// copy; poll() checks the fence without waiting and, once it has signalled, makes the words
// readable. While a request is in flight further requests are ignored, so the words are one or a
// few frames old and the GPU is never stalled.
#include "gl/handles.h"

#include <cstdint>

namespace mfem::gl {

class StatusReadback {
 public:
  // words >= 1 (std::invalid_argument otherwise); std::runtime_error if the buffer cannot be mapped.
  explicit StatusReadback(std::size_t words, const char* label);
  ~StatusReadback();
  StatusReadback(const StatusReadback&) = delete;
  StatusReadback& operator=(const StatusReadback&) = delete;

  // Copies count() words of `source` from byte `offset` (glCopyNamedBufferSubData) and fences
  // (std::invalid_argument when they do not lie inside `source`);
  // does nothing while an earlier request is still in flight. Returns whether it copied.
  bool request(const Buffer& source, GLintptr offset = 0);
  // True when a request's words have arrived since the last poll. Never waits unless wait = true,
  // which blocks until the request in flight has signalled (a stall: for summaries and tests only).
  bool poll(bool wait = false);
  void forget();  // drops the request in flight (its words never become readable)
  bool inFlight() const { return fence_ != nullptr; }
  // The newest arrived words (zeros before the first); valid until the next request() that copies.
  const std::uint32_t* words() const { return mapped_; }
  std::size_t count() const { return count_; }
  std::size_t bytes() const { return std::size_t(staging_.size()); }  // GPU storage it owns

 private:
  std::size_t count_;
  Buffer staging_;
  const std::uint32_t* mapped_ = nullptr;
  GLsync fence_ = nullptr;
};

}  // namespace mfem::gl
