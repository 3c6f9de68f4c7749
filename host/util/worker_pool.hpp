// host/util: a fixed set of worker threads for node- and hex-parallel loops. A loop over `count`
// items is cut into a fixed partition of contiguous chunks (kChunksPerWorker per worker, the same
// chunks for the same count); the caller and the workers take chunks until none is left, so a
// worker the OS has not scheduled yet (a loaded machine) delays nothing. Callers keep results per
// worker and combine them with integer sums, minima and maxima, so nothing depends on which
// thread ran what.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hexsmooth {

// One worker's accumulator, alone on its cache line: two workers' counters in one line would
// move the line between cores on every item they count (false sharing).
template <typename T>
struct alignas(64) WorkerSlot {
  T value{};
};

class WorkerPool {
 public:
  // fn(worker, begin, end): the items [begin, end) of one chunk, run by thread `worker`.
  using ChunkFn = std::function<void(int, size_t, size_t)>;

  // workers >= 1; the calling thread is worker 0. The other threads start at the first run that
  // splits, so a pool whose loops all stay small (a small mesh) starts none.
  explicit WorkerPool(int workers);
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
  static constexpr uint32_t kChunksPerWorker = 4;

  void start_threads();
  void work(int worker);
  // Takes the next chunk of run `generation`; false when that run has none left (or is over).
  bool take(uint32_t generation, uint32_t& chunk);
  // Runs chunks of run `generation` until none is left.
  void take_chunks(int worker, uint32_t generation, const ChunkFn& fn, size_t count);
  void finished_one();

  const int workers_;
  const uint32_t chunks_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const ChunkFn* fn_ = nullptr;
  size_t count_ = 0;
  uint32_t generation_ = 0;        // one per run
  std::atomic<uint64_t> next_{0};  // generation << 32 | the next chunk to take
  std::atomic<int> in_flight_{0};  // workers between trying to take a chunk and finishing it
  bool stop_ = false;
};

}  // namespace hexsmooth
