#pragma once
// ThreadPool: a fixed set of worker threads running parallelFor over [0, n) in contiguous chunks.
// The calling thread takes part; parallelFor returns when every index is done. With 1 thread
// everything runs inline. Exceptions from the body are rethrown in the caller (first one wins).
// A substep dispatches two or three sweeps of a few hundred microseconds each, so the workers and the
// caller spin for up to kSpinMicroseconds before they sleep on the condition variables: a futex
// sleep and wake costs tens of microseconds on a busy or virtual machine.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mfem::sim::core {

class ThreadPool {
 public:
  explicit ThreadPool(unsigned threads);  // 0 = std::thread::hardware_concurrency()
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }
  // body(begin, end) is called on disjoint ranges covering [0, n).
  void parallelFor(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

 private:
  void work(unsigned index);
  void runChunk(unsigned index);

  static constexpr int kSpinMicroseconds = 50;

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<unsigned> generation_{0}, pending_{0};  // generation_ only grows under mutex_
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;  // under mutex_
};

// body(begin, end) over [0, n): on the pool when there is one, else serially in the calling thread
// (the solvers' sweeps take an optional pool).
void forEach(ThreadPool* pool, std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace mfem::sim::core
