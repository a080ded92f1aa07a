// Autosave: the open painting goes to this process's recovery file (src/io/recovery.h) at a
// fixed interval and shortly after every stroke, written by a worker thread so that a slow
// disk never stalls the UI. A clean exit, or a save that makes it unneeded, removes it.
#pragma once

#include "io/recovery.h"

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace wp {

class Autosaver {
 public:
  explicit Autosaver(RecoveryFile file = RecoveryFile());
  ~Autosaver();  // finishes a write in progress; leaves the file (a crash leaves it too)
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  // Queues a write; a newer request replaces one that has not started yet.
  void save(Document document, std::string originalPath);
  // Drops any queued write and removes the recovery file (after a save, on a clean exit).
  void discard();
  // Blocks until the queue is empty (tests; a clean exit).
  void flush();
  // Why the last write failed; empty when it worked.
  std::string lastError() const;
  // Why writing began to fail, once: the first failure after writes that worked (or none),
  // returned by one call only; empty otherwise. A user is told once, not every interval.
  std::string newFailure();
  const std::string& path() const { return file_.path(); }

  // The schedule, kept by the UI thread alone (the worker never reads it): a save every
  // interval while there are unsaved changes and half a second after a stroke ends, and a
  // look at the painting's file once a second. Times are SDL_GetTicks64's, in ms.
  void setInterval(std::uint64_t intervalMs, std::uint64_t now);
  void soon() { soon_ = true; }  // a stroke just ended, or a change like one: autosave soon
  // Each frame: whether to save now (the painting `dirty`); if so, the next save is due an
  // interval later.
  bool due(std::uint64_t now, bool dirty);
  // Whether to look at the painting's file again now (DocumentSession::fileChangedOnDisk).
  bool fileCheckDue(std::uint64_t now);

 private:
  struct Job {
    Document document;
    std::string originalPath;
  };
  void run();

  RecoveryFile file_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Job> pending_;
  bool writing_ = false;
  bool stop_ = false;
  std::string lastError_;
  std::string unreported_;  // newFailure's
  std::thread worker_;

  std::uint64_t intervalMs_ = 30000;
  std::uint64_t next_ = 0;  // the next save while dirty
  bool soon_ = false;
  std::uint64_t nextFileCheck_ = 0;
};

}  // namespace wp
