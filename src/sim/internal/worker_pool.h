// A fixed team of threads that runs one job at a time on all of them: the fast stepper's
// phase 1 on several cores. The caller is member 0 and works too, so a team of one starts
// no thread at all.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace wp {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned size);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  // job(member) on every member, member 0 on the calling thread; returns when all are done.
  // Everything written before the call is seen by the job, and everything the job wrote is
  // seen after it.
  void run(const std::function<void(unsigned)>& job);

 private:
  void work(unsigned member);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::uint64_t generation_ = 0;  // counts the jobs started
  unsigned running_ = 0;          // members of the current job not finished yet
  bool stop_ = false;
};

}  // namespace wp
