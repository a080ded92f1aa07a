// File > Open Recent: the paintings last opened or saved, newest first, kept in a text file
// (one absolute path a line) beside the autosaves, so that they outlive the app.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace wp {

class RecentFiles {
 public:
  static constexpr std::size_t kMax = 10;

  // Reads `listFile` (a missing or unreadable list is an empty one).
  explicit RecentFiles(std::string listFile);

  const std::vector<std::string>& files() const { return files_; }
  // `file` to the front (once), then the list is written back. Writing is best effort: a
  // list that cannot be written costs only the list, never a painting.
  void add(const std::string& file);
  void remove(const std::string& file);
  // The open painting's `file`, opened or saved under a name: to the front once it is on
  // disk, and not again until another is noted.
  void note(const std::string& file);

 private:
  void store() const;

  std::string listFile_;
  std::vector<std::string> files_;
  std::string noted_;  // the file last noted
};

}  // namespace wp
