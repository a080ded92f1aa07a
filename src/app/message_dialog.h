// The app's message box ("Waterpaint"): why a file did not open or save, what an export made,
// that autosave stopped working. One message at a time, a newer one replacing it; a failed
// save's message offers Save As, the way out that keeps the painting. A unit of its own so
// that whoever has something to say calls show(), and the box is drawn in one place.
#pragma once

#include <functional>
#include <string>

namespace wp {

class MessageDialog {
 public:
  void show(const std::string& text, bool offerSaveAs = false);
  // The message shown; empty when none is.
  const std::string& text() const { return text_; }
  void dismiss() { text_.clear(); }
  bool offersSaveAs() const { return !text_.empty() && offersSaveAs_; }
  // Closes the message; true when the answer is the Save As it offered.
  bool answer(bool saveAs);
  // Each frame: the box while there is a message; a button calls `answered(saveAs)`.
  void draw(const std::function<void(bool saveAs)>& answered);

 private:
  std::string text_;
  bool opened_ = false;  // its popup opened for this message
  bool offersSaveAs_ = false;
};

}  // namespace wp
