#include "util/worker_pool.hpp"

#include <algorithm>
#include <cstdlib>

namespace hexsmooth {

WorkerPool::WorkerPool(int workers)
    : workers_(std::max(1, workers)), chunks_(uint32_t(workers_) * kChunksPerWorker) {}

void WorkerPool::start_threads() {
  for (int w = 1; w < workers_; ++w) threads_.emplace_back([this, w] { work(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(size_t count, const ChunkFn& fn, size_t min_per_worker) {
  if (workers_ == 1 || count < min_per_worker * size_t(workers_)) {
    fn(0, 0, count);
    return;
  }
  if (threads_.empty()) start_threads();
  uint32_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation = ++generation_;
    fn_ = &fn, count_ = count;
    next_ = uint64_t(generation) << 32;
  }
  start_.notify_all();
  take_chunks(0, generation, fn, count);
  // Every chunk is taken; wait for those the workers are still running.
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return in_flight_ == 0; });
}

bool WorkerPool::take(uint32_t generation, uint32_t& chunk) {
  uint64_t cur = next_.load();
  for (;;) {
    if (uint32_t(cur >> 32) != generation || uint32_t(cur) >= chunks_) return false;
    if (next_.compare_exchange_weak(cur, cur + 1)) {
      chunk = uint32_t(cur);
      return true;
    }
  }
}

void WorkerPool::take_chunks(int worker, uint32_t generation, const ChunkFn& fn, size_t count) {
  for (;;) {
    if (worker != 0) ++in_flight_;  // before taking: the caller then waits for this chunk
    uint32_t c;
    const bool took = take(generation, c);
    if (took) fn(worker, count * c / chunks_, count * (c + 1) / chunks_);
    if (worker != 0) finished_one();
    if (!took) return;
  }
}

void WorkerPool::finished_one() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (--in_flight_ == 0) done_.notify_one();
}

void WorkerPool::work(int worker) {
  uint32_t seen = 0;
  for (;;) {
    const ChunkFn* fn;
    size_t count;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_, fn = fn_, count = count_;
    }
    take_chunks(worker, seen, *fn, count);
  }
}

int WorkerPool::default_workers() {
  if (const char* env = std::getenv("HEXSMOOTH_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return n;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace hexsmooth
