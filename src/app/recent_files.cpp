#include "app/recent_files.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace wp {
namespace fs = std::filesystem;

RecentFiles::RecentFiles(std::string listFile) : listFile_(std::move(listFile)) {
  std::ifstream in(listFile_);
  for (std::string line; files_.size() < kMax && std::getline(in, line);) {
    if (!line.empty() && std::find(files_.begin(), files_.end(), line) == files_.end())
      files_.push_back(line);
  }
}

void RecentFiles::add(const std::string& file) {
  std::error_code ec;
  const std::string path = fs::absolute(file, ec).lexically_normal().string();
  if (ec) return;
  files_.erase(std::remove(files_.begin(), files_.end(), path), files_.end());
  files_.insert(files_.begin(), path);
  if (files_.size() > kMax) files_.resize(kMax);
  store();
}

void RecentFiles::remove(const std::string& file) {
  files_.erase(std::remove(files_.begin(), files_.end(), file), files_.end());
  store();
}

// A list is whole or not there (writeFileAtomically); one that cannot be written is only a
// convenience lost, so nothing is said.
void RecentFiles::store() const {
  std::error_code ec;
  fs::create_directories(fs::path(listFile_).parent_path(), ec);
  std::string text, error;
  for (const std::string& f : files_) text += f + '\n';
  writeFileAtomically(listFile_, text, error);
}

void RecentFiles::note(const std::string& file) {
  std::error_code ec;
  if (file == noted_ || file.empty() || !fs::exists(file, ec)) return;
  add(file);
  noted_ = file;
}

}  // namespace wp
