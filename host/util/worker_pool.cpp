#include "util/worker_pool.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace hexsmooth {
namespace {

// The chunk of worker w out of n over count items: contiguous, sizes differing by at most one.
void chunk(size_t count, int n, int w, size_t& begin, size_t& end) {
  begin = count * size_t(w) / size_t(n);
  end = count * size_t(w + 1) / size_t(n);
}

}  // namespace

WorkerPool::WorkerPool(int workers) : workers_(std::max(1, workers)) {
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
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn_ = &fn, count_ = count, pending_ = workers_ - 1, ++generation_;
  }
  start_.notify_all();
  size_t begin, end;
  chunk(count, workers_, 0, begin, end);
  fn(0, begin, end);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  fn_ = nullptr;
}

void WorkerPool::work(int worker) {
  long seen = 0;
  for (;;) {
    const ChunkFn* fn;
    size_t count;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_, fn = fn_, count = count_;
    }
    size_t begin, end;
    chunk(count, workers_, worker, begin, end);
    (*fn)(worker, begin, end);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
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
