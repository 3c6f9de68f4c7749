// host/util: a fixed set of worker threads for node- and hex-parallel loops. A loop over `count`
// items is cut into one contiguous chunk per worker, the same chunks for the same count, and the
// caller waits for all of them. Callers keep results per worker and combine them with integer
// sums, minima and maxima, so nothing depends on which thread ran what.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hexsmooth {

class WorkerPool {
 public:
  // fn(worker, begin, end): the items [begin, end) of chunk `worker`.
  using ChunkFn = std::function<void(int, size_t, size_t)>;

  explicit WorkerPool(int workers);  // workers >= 1; the calling thread is worker 0
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const { return workers_; }
  // Runs fn over the chunks of [0, count); a loop smaller than min_per_worker items per worker
  // runs as one chunk on the caller (a thread hand-off costs more than it saves).
  void run(size_t count, const ChunkFn& fn, size_t min_per_worker = 2048);

  // HEXSMOOTH_THREADS where set (>= 1), else std::thread::hardware_concurrency (at least 1).
  static int default_workers();

 private:
  void work(int worker);

  const int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const ChunkFn* fn_ = nullptr;
  size_t count_ = 0;
  long generation_ = 0;  // one per run, so each worker takes each run once
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace hexsmooth
