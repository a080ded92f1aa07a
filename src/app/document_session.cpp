#include "app/document_session.h"

#include "io/painting_file.h"

#include <filesystem>

namespace wp {

void DocumentSession::reset() {
  document = Document{};
  path.clear();
  dirty = false;
  undo.clear();
  stamp = {};
}

void DocumentSession::resetAs(const std::string& file) {
  reset();
  path = file;
}

bool DocumentSession::open(const std::string& file, std::string& error) {
  Document loaded;
  if (!loadDocument(file, loaded, error)) return false;
  adopt(std::move(loaded), file);
  return true;
}

void DocumentSession::adopt(Document loaded, const std::string& file, bool inFile) {
  document = std::move(loaded);
  path = file;
  dirty = !inFile;
  undo.clear();
  stamp = stampOf(file);
  // Left by a process killed while it saved here (io/atomic_file.h).
  if (!file.empty()) removeStaleTemporaries(folder());
}

std::string DocumentSession::folder() const {
  return path.empty() ? std::string() : std::filesystem::path(path).parent_path().string();
}

Document DocumentSession::withLive(const SimThread& sim) const {
  Document d = document;
  const std::shared_ptr<const SimState> live = sim.current(d.history);
  d.painting.water = live->water;
  d.painting.params = live->params;
  d.painting.step = live->step;
  return d;
}

Document DocumentSession::toSave(const std::string& file, const SimThread& sim) const {
  Document d = withLive(sim);
  // The same picture, named for where the painting goes: relative to its new folder when
  // inside it, else absolute (a relative name would point elsewhere from another folder).
  if (!d.sheet.underlay.empty())
    d.sheet.underlay = underlayPathFor(file, resolveUnderlay(path, d.sheet.underlay));
  return d;
}

void DocumentSession::markSaved(Document saved, const std::string& file) {
  document = std::move(saved);
  path = file;
  dirty = false;
  stamp = stampOf(file);
}

bool DocumentSession::save(const std::string& file, const SimThread& sim, std::string& error) {
  Document d = toSave(file, sim);
  if (!saveDocument(file, d, error)) return false;
  markSaved(std::move(d), file);
  return true;
}

bool DocumentSession::fileChangedOnDisk() {
  if (path.empty()) return false;
  const FileStamp now = stampOf(path);
  if (now == stamp) return false;
  stamp = now;
  return true;
}

std::string DocumentSession::title() const {
  const std::string name =
      path.empty() ? std::string("Untitled") : std::filesystem::path(path).filename().string();
  return name + (dirty ? "*" : "") + " - Waterpaint";
}

}  // namespace wp
