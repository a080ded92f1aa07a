#include "app/recent_files.h"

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

// Written next to the list and renamed over it: a list is whole or not there.
void RecentFiles::store() const {
  std::error_code ec;
  fs::create_directories(fs::path(listFile_).parent_path(), ec);
  const std::string temporary = listFile_ + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const std::string& f : files_) out << f << '\n';
    if (!out.flush()) return;
  }
  fs::rename(temporary, listFile_, ec);
}

}  // namespace wp
