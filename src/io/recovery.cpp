#include "io/recovery.h"

#include "io/atomic_file.h"
#include "io/internal/json_fields.h"
#include "io/internal/painting_file_json.h"
#include "io/painting_file.h"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>

namespace wp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPrefix = "recovery-";
constexpr const char* kSuffix = ".json";

bool processIsRunning(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The process ID in a recovery file's name, or -1 when the name is not one of ours.
long pidOf(const fs::path& file) {
  const std::string name = file.filename().string();
  const std::string prefix = kPrefix, suffix = kSuffix;
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.substr(name.size() - suffix.size()) != suffix) {
    return -1;
  }
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
  return std::stol(digits);
}

}  // namespace

std::string recoveryFolder() {
  if (const char* dir = std::getenv("WATERPAINT_RECOVERY_DIR"); dir && *dir) return dir;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) {
    return (fs::path(state) / "waterpaint").string();
  }
  const char* home = std::getenv("HOME");
  return (fs::path(home && *home ? home : "/tmp") / ".local" / "state" / "waterpaint").string();
}

RecoveryFile::RecoveryFile(std::string folder)
    : folder_(std::move(folder)),
      path_((fs::path(folder_) / (kPrefix + std::to_string(::getpid()) + kSuffix)).string()) {}

bool RecoveryFile::write(const Document& document, const std::string& originalPath,
                         bool unsavedChanges, std::string& error) const {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) {
    error = "cannot create the recovery folder " + folder_ + ": " + ec.message();
    return false;
  }
  const json_fields::Json info = {{"original_path", originalPath},
                                  {"unsaved_changes", unsavedChanges}};
  return writeFileAtomically(path_, serializeDocument(document, "\"recovery\": " + info.dump()),
                             error);
}

void RecoveryFile::remove() const {
  std::error_code ignored;
  fs::remove(path_, ignored);
}

std::vector<RecoveryInfo> findOrphanedRecoveries(const std::string& folder) {
  std::vector<std::pair<fs::file_time_type, RecoveryInfo>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const long pid = pidOf(entry.path());
    if (pid < 0 || processIsRunning(pid) || !entry.is_regular_file(ec)) continue;
    RecoveryInfo info;
    info.path = entry.path().string();
    found.emplace_back(entry.last_write_time(ec), info);
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<RecoveryInfo> result;
  for (auto& [time, info] : found) result.push_back(std::move(info));
  return result;
}

bool loadRecovery(const std::string& path, Document& out, RecoveryInfo& info, std::string& error) {
  RecoveryInfo result;
  result.path = path;
  const auto readOrigin = [&result](const json_fields::Json& root) {
    const auto it = root.find("recovery");  // optional
    if (it == root.end() || !it->is_object()) return;
    try {
      result.originalPath = it->value("original_path", std::string());
      result.unsavedChanges = it->value("unsaved_changes", true);
    } catch (const json_fields::Json::exception&) {
      // Only the origin is lost; the painting itself is safe.
    }
  };
  Document d;
  if (!readPaintingFile(path, d, error, readOrigin)) return false;
  // A relative underlay is relative to the painting's own file, not to the recovery folder.
  if (const std::string missing = missingUnderlay(result.originalPath, d.sheet); !missing.empty()) {
    result.warning = "The painting was restored, but its underlay picture is missing: " + missing +
                     ". Put it back there and open the painting again to see it under the water.";
  }
  out = std::move(d);
  info = std::move(result);
  return true;
}

}  // namespace wp
