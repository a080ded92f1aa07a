// A job on a worker thread behind a modal progress bar: opening or saving a big painting,
// a re-flow. What the job returns runs on the UI thread once it is done, so the job itself
// touches nothing the UI holds. One at a time: the modal blocks asking for another.
#pragma once

#include <SDL.h>

#include <functional>
#include <future>
#include <optional>
#include <string>

namespace wp {

class BackgroundJob {
 public:
  // Runs `work` on a worker thread; `label` ("Saving x.wpaint") and `expectedSeconds` make
  // the progress bar. Asked for while one runs, it does nothing.
  void start(std::string label, double expectedSeconds,
             std::function<std::function<void()>()> work);
  bool busy() const { return job_.has_value(); }
  // Each frame: the progress bar, and the job's result run once it is done.
  void draw();

 private:
  struct Job {
    std::string label;
    double expectedSeconds = 1;
    Uint64 started = 0;
    std::future<std::function<void()>> done;
  };
  std::optional<Job> job_;
};

}  // namespace wp
