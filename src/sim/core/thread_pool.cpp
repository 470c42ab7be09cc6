#include "sim/core/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace mfem::sim::core {
namespace {

// Spins until done() or `microseconds` have passed; true when done() held.
template <typename Done>
bool spinUntil(Done done, int microseconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(microseconds);
  for (int i = 0;; ++i) {
    if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if ((i & 63) == 63 && std::chrono::steady_clock::now() > end) return done();
  }
}

}  // namespace

ThreadPool::ThreadPool(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::runChunk(unsigned index) {
  const std::size_t chunks = size();
  const std::size_t begin = n_ * index / chunks, end = n_ * (index + 1) / chunks;
  if (begin == end) return;
  try {
    (*body_)(begin, end);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void ThreadPool::work(unsigned index) {
  unsigned seen = 0;
  for (;;) {
    const auto dispatched = [&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; };
    if (!spinUntil(dispatched, kSpinMicroseconds)) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, dispatched);
    }
    if (stop_) return;
    seen = generation_.load(std::memory_order_acquire);
    runChunk(index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard lock(mutex_);  // the caller checks pending_ under the mutex before it sleeps
      done_.notify_one();
    }
  }
}

void ThreadPool::parallelFor(std::size_t n,
                             const std::function<void(std::size_t, std::size_t)>& body) {
  if (workers_.empty() || n < 2) {
    if (n > 0) body(0, n);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    n_ = n;
    error_ = nullptr;
    pending_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  runChunk(0);
  const auto finished = [&] { return pending_.load(std::memory_order_acquire) == 0; };
  if (!spinUntil(finished, kSpinMicroseconds)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, finished);
  }
  std::lock_guard lock(mutex_);
  body_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void forEach(ThreadPool* pool, std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) {
  if (pool) pool->parallelFor(n, body);
  else body(0, n);
}

}  // namespace mfem::sim::core
