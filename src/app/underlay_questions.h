// The painting's underlay picture, as the app asks about it and changes it. A painting just
// opened may name a picture that is missing ("Picture missing": locate it, forget it, or keep
// its name until it is put back), or one outside the painting's folder ("Picture from
// elsewhere"): a painting from someone else could name any picture on this computer, which
// would then be in what is exported, so it is neither drawn nor exported until the user
// agrees. This unit holds what is asked and what is hidden, draws both questions, and embeds
// or links the picture (the Render panel); the App opens the browser that locates one.
#pragma once

#include "app/document_session.h"

#include <functional>
#include <string>

namespace wp {

// The answers to "Picture missing". Locate opens the browser for a picture (use takes the
// one chosen); Forget clears sheet.underlay; Keep leaves the painting naming it, to be put
// back. Locate and Forget are changes to save.
enum class PictureAnswer { Locate, Forget, Keep };

class UnderlayQuestions {
 public:
  explicit UnderlayQuestions(DocumentSession& session) : session_(session) {}

  // A painting just opened from its file: a missing picture is said (for the artist: the
  // picture and where it was looked for), and one outside the painting's folder is hidden
  // and asked about (underlayOutsideFolder).
  void check();

  // What is missing and where it was looked for, while "Picture missing" is up (else empty).
  const std::string& missing() const { return missing_; }
  // True when the answer asks for the browser (Locate); nothing is done when not asking.
  bool answerMissing(PictureAnswer answer);
  // `file` as the painting's underlay, from now on (a change to save).
  void use(const std::string& file);

  // The hidden picture's path while "Picture from elsewhere" is up, else empty. Until the
  // user answers Show it, the picture is neither drawn nor exported (Not now: for as long
  // as this painting is open; the painting keeps naming it).
  std::string outside() const { return askingOutside_ ? hidden_ : std::string(); }
  void answerOutside(bool show);
  // `d` as it may be drawn or exported: without the hidden picture.
  Document withoutHidden(Document d) const;

  // The Render panel's Embed the picture: the linked file's bytes into the painting. False
  // with nothing to do, or with the reason in `error` when it cannot be read or carried.
  bool embed(std::string& error);
  // The Render panel's Link to the file: back to the file sheet.underlay names.
  void link();

  // Each frame: the question that is up (none unless `mayOpen`); "Picture missing" answers
  // through `answered`.
  void draw(bool mayOpen, const std::function<void(PictureAnswer)>& answered);

 private:
  DocumentSession& session_;
  std::string missing_;
  // The opened painting's picture (resolveUnderlay), outside its folder and not agreed to:
  // not drawn, however the painting names it (Save As elsewhere renames it).
  std::string hidden_;
  bool askingOutside_ = false;
};

}  // namespace wp
