#include "app/autosave.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <utility>

namespace wp {

Autosaver::Autosaver(RecoveryFile file) : file_(std::move(file)), worker_([this] { run(); }) {
  removeStaleTemporaries(folderOf(file_.path()));  // what a killed app was writing
}

Autosaver::~Autosaver() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void Autosaver::save(Document document, std::string originalPath) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Job{std::move(document), std::move(originalPath)};
  }
  wake_.notify_all();
}

void Autosaver::discard() {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_.reset();
  idle_.wait(lock, [this] { return !writing_; });  // a write in flight would recreate it
  file_.remove();
}

void Autosaver::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && !writing_; });
}

std::string Autosaver::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastError_;
}

std::string Autosaver::newFailure() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(unreported_, std::string());
}

void Autosaver::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (!pending_) return;  // stopping with nothing queued
    Job job = std::move(*pending_);
    pending_.reset();
    writing_ = true;
    lock.unlock();
    std::string error;
    const bool ok = file_.write(job.document, job.originalPath, true, error);
    lock.lock();
    writing_ = false;
    if (!ok && lastError_.empty()) unreported_ = error;
    lastError_ = ok ? std::string() : error;
    idle_.notify_all();
    if (stop_ && !pending_) return;
  }
}

void Autosaver::setInterval(std::uint64_t intervalMs, std::uint64_t now) {
  intervalMs_ = intervalMs;
  next_ = now + intervalMs_;
}

bool Autosaver::due(std::uint64_t now, bool dirty) {
  if (soon_) {
    // Shortly after: the stroke's last samples are in a step by then.
    next_ = std::min(next_, now + 500);
    soon_ = false;
  }
  if (!dirty || now < next_) return false;
  next_ = now + intervalMs_;
  return true;
}

bool Autosaver::fileCheckDue(std::uint64_t now) {
  if (now < nextFileCheck_) return false;
  nextFileCheck_ = now + 1000;
  return true;
}

}  // namespace wp
