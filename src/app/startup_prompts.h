// The two questions the app may ask as it starts: a painting that a crashed or killed
// Waterpaint left in the recovery folder ("Restore painting", asked first), and, started
// without a painting, the last one worked on ("Welcome back"). This unit finds what to
// offer, draws the questions and says what the user answered; the App acts on the answer.
#pragma once

#include "io/recovery.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace wp {

class StartupPrompts {
 public:
  // `folder`: where to look for what a crashed app left (the recovery folder).
  explicit StartupPrompts(std::string folder = wp::recoveryFolder())
      : recoveryFolder_(std::move(folder)) {}
  const std::string& recoveryFolder() const { return recoveryFolder_; }
  // Looks for what to offer. `lastFile`: the painting last opened or saved, to offer when
  // the app started without one (empty: none).
  void find(const std::string& lastFile);

  // The recovery offered (the newest left behind); null once answered.
  const RecoveryInfo* recovery() const { return orphans_.empty() ? nullptr : &orphans_.front(); }
  // Answered (restored, or discarded): every recovery file left behind is deleted.
  void dropRecoveries();
  // The painting offered ("Welcome back") while that question is up, else empty.
  const std::string& offeredLast() const { return offeredLast_; }
  void dropOfferedLast() { offeredLast_.clear(); }

  enum class Answer { Restore, Discard, OpenLast, NotNow };
  // Each frame: the question that is up (none while `otherQuestion` is); `answered` acts on
  // the user's answer at once, and the question closes once it has dropped what it offered.
  void draw(bool otherQuestion, const std::function<void(Answer)>& answered);

 private:
  std::string recoveryFolder_;
  std::vector<RecoveryInfo> orphans_;  // newest first
  std::string offeredLast_;
};

}  // namespace wp
