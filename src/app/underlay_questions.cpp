#include "app/underlay_questions.h"

#include "app/question.h"
#include "io/painting_file.h"
#include "io/picture.h"

#include <imgui.h>

namespace wp {

void UnderlayQuestions::check() {
  const SheetSettings& sheet = session_.document.sheet;
  missing_.clear();
  hidden_.clear();
  askingOutside_ = false;
  if (const std::string missing = missingUnderlay(session_.path, sheet); !missing.empty()) {
    missing_ = "The picture under this painting's water is missing: " + missing + ".";
  } else if (!sheet.picture && underlayOutsideFolder(session_.path, sheet.underlay)) {
    hidden_ = resolveUnderlay(session_.path, sheet.underlay);
    askingOutside_ = true;
  }
}

bool UnderlayQuestions::answerMissing(PictureAnswer answer) {
  if (missing_.empty()) return false;
  missing_.clear();
  if (answer == PictureAnswer::Forget) {
    session_.document.sheet.underlay.clear();
    session_.dirty = true;
  }
  return answer == PictureAnswer::Locate;
}

void UnderlayQuestions::use(const std::string& file) {
  session_.document.sheet.underlay = underlayPathFor(session_.path, file);
  session_.dirty = true;
}

void UnderlayQuestions::answerOutside(bool show) {
  askingOutside_ = false;
  if (show) hidden_.clear();
}

Document UnderlayQuestions::withoutHidden(Document d) const {
  if (!hidden_.empty() && resolveUnderlay(session_.path, d.sheet.underlay) == hidden_)
    d.sheet.underlay.clear();
  return d;
}

bool UnderlayQuestions::embed(std::string& error) {
  SheetSettings& sheet = session_.document.sheet;
  if (sheet.underlay.empty() || sheet.picture) return false;
  PictureRef picture;
  if (!readEmbeddablePicture(resolveUnderlay(session_.path, sheet.underlay), picture, error))
    return false;
  sheet.picture = std::move(picture);
  hidden_.clear();  // asked for: read, and shown
  session_.dirty = true;
  return true;
}

void UnderlayQuestions::link() {
  SheetSettings& sheet = session_.document.sheet;
  if (!sheet.picture || sheet.underlay.empty()) return;
  sheet.picture = PictureRef{};
  session_.dirty = true;
}

void UnderlayQuestions::draw(bool mayOpen, const std::function<void(PictureAnswer)>& answered) {
  drawQuestion(
      "Picture from elsewhere", mayOpen, [this] { return askingOutside_; },
      [this] {
        ImGui::Text("This painting shows a picture from outside its folder under the water:");
        ImGui::TextUnformatted(outside().c_str());
        ImGui::TextUnformatted(
            "A painting from someone else could name any picture on this "
            "computer, which would then be in what you export. Show it?");
        if (ImGui::Button("Show it")) answerOutside(true);
        ImGui::SameLine();
        if (leaveAsItIsButton("Not now")) answerOutside(false);
      });
  drawQuestion(
      "Picture missing", mayOpen, [this] { return !missing_.empty(); },
      [&] {
        ImGui::TextUnformatted(missing_.c_str());
        ImGui::TextUnformatted(
            "The water is shown on the bare sheet. Find the picture, or paint "
            "on without it (Not now keeps its name in the painting, so that "
            "it shows again once it is put back).");
        if (ImGui::Button("Locate...")) answered(PictureAnswer::Locate);
        ImGui::SameLine();
        if (ImGui::Button("Forget the picture")) answered(PictureAnswer::Forget);
        ImGui::SameLine();
        if (leaveAsItIsButton("Not now")) answered(PictureAnswer::Keep);
      });
}

}  // namespace wp
