#include "sim/internal/worker_pool.h"
#include "sim/stepper.h"

namespace wp {

WorkerPool::WorkerPool(unsigned size) {
  for (unsigned m = 1; m < size; ++m) workers_.emplace_back([this, m] { work(m); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(const std::function<void(unsigned)>& job) {
  if (workers_.empty()) return job(0);
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    running_ = size();
    ++generation_;
  }
  start_.notify_all();
  job(0);
  std::unique_lock lock(mutex_);
  if (--running_ == 0) return;
  done_.wait(lock, [&] { return running_ == 0; });
}

void WorkerPool::work(unsigned member) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* job = nullptr;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(member);
    std::lock_guard lock(mutex_);
    if (--running_ == 0) done_.notify_one();
  }
}

unsigned hardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace wp
