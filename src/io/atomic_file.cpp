#include "io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace wp {
namespace {

// What marks a temporary file: ".NAME" + kMark + "PID-XXXXXX".
constexpr std::string_view kMark = ".tmp-";

bool writeAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// The process that made the temporary file `name`, or 0 when `name` is not one of ours.
pid_t writerOf(std::string_view name) {
  const std::size_t mark = name.rfind(kMark);
  if (name.empty() || name[0] != '.' || mark == std::string_view::npos) return 0;
  std::string_view rest = name.substr(mark + kMark.size());  // "PID-XXXXXX"
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string_view::npos || rest.size() - dash - 1 != 6) return 0;
  long pid = 0;
  for (const char c : rest.substr(0, dash)) {
    if (c < '0' || c > '9' || pid > 1'000'000'000) return 0;
    pid = pid * 10 + (c - '0');
  }
  return static_cast<pid_t>(pid);
}

}  // namespace

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string fileNameOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string writeFailure(const std::string& path, int code) {
  const std::string folder = folderOf(path);
  std::string why;
  switch (code) {
    case EROFS: why = "the folder " + folder + " is on a read-only disk"; break;
    case EACCES:
    case EPERM: why = "you may not write in the folder " + folder; break;
    case ENOSPC:
    case EDQUOT: why = "the disk is full (no space left for it in " + folder + ")"; break;
    case ENOENT: why = "the folder " + folder + " does not exist"; break;
    case ENOTDIR: why = folder + " is not a folder"; break;
    case EFBIG: why = "the file would be larger than this system allows"; break;
    default: why = std::strerror(code); break;
  }
  return "cannot write " + path + ": " + why;
}

int createTemporaryBeside(const std::string& path, std::string& temporary, std::string& error) {
  const std::string pattern = folderOf(path) + "/." + fileNameOf(path) + std::string(kMark) +
                              std::to_string(::getpid()) + "-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    error = writeFailure(path, errno);
    return -1;
  }
  temporary = name.data();
  // mkstemp makes the file 0600; what we write is an ordinary document.
  if (::fchmod(fd, 0644) != 0) {
    error = writeFailure(path, errno);
    ::close(fd);
    ::unlink(temporary.c_str());
    return -1;
  }
  return fd;
}

void removeStaleTemporaries(const std::string& folder) {
  // Once a folder per process: a temporary is stale only once its writer died, and one
  // killed while this process runs is swept by the next to write there. Every save and
  // autosave would otherwise read the whole folder.
  static std::mutex mutex;
  static std::set<std::string> swept;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(folder).second) return;
  }
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return;
  while (const dirent* entry = ::readdir(dir)) {
    const pid_t writer = writerOf(entry->d_name);
    // kill(pid, 0) fails with ESRCH only when no such process runs (EPERM: it runs).
    if (writer > 0 && writer != ::getpid() && ::kill(writer, 0) != 0 && errno == ESRCH)
      ::unlinkat(::dirfd(dir), entry->d_name, 0);
  }
  ::closedir(dir);
}

void syncFolderOf(const std::string& path) {
  const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

FileStamp stampOf(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return {};
  return FileStamp{true, static_cast<std::uint64_t>(info.st_dev),
                   static_cast<std::uint64_t>(info.st_ino),
                   static_cast<std::uint64_t>(info.st_size),
                   std::int64_t{info.st_mtim.tv_sec} * 1'000'000'000 + info.st_mtim.tv_nsec};
}

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) {
    error = "cannot write " + path + ": it is a folder";
    return false;
  }
  removeStaleTemporaries(folderOf(path));
  std::string tmp;
  const int fd = createTemporaryBeside(path, tmp, error);
  if (fd < 0) return false;
  int failed = writeAll(fd, contents) ? 0 : errno;
  if (failed == 0 && ::fsync(fd) != 0) failed = errno;
  if (::close(fd) != 0 && failed == 0) failed = errno;
  if (failed == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) failed = errno;
  if (failed != 0) {
    ::unlink(tmp.c_str());
    error = writeFailure(path, failed);
    return false;
  }
  syncFolderOf(path);
  return true;
}

bool readFile(const std::string& path, std::size_t maxBytes, std::string& contents,
              std::string& error) {
  // Without blocking: opening a FIFO (or a device) for reading waits for a writer, and a
  // painting could name one; it is refused below as not a regular file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    error = "cannot open " + path + ": not a regular file";
    ::close(fd);
    return false;
  }
  if (static_cast<std::size_t>(info.st_size) > maxBytes) {
    error = path + ": the file is " + std::to_string(info.st_size) +
            " bytes, more than the limit of " + std::to_string(maxBytes);
    ::close(fd);
    return false;
  }
  std::string data;
  data.resize(static_cast<std::size_t>(info.st_size));
  std::size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got != data.size()) {
    error = "cannot read " + path + ": the file changed or could not be read whole";
    return false;
  }
  contents = std::move(data);
  return true;
}

}  // namespace wp
