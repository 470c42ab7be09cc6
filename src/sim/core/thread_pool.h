#pragma once
// ThreadPool: a fixed set of worker threads running parallelFor over [0, n) in contiguous chunks.
// The calling thread takes part; parallelFor returns when every index is done. With 1 thread
// everything runs inline. Exceptions from the body are rethrown in the caller (first one wins).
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

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  unsigned generation_ = 0, pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace mfem::sim::core
