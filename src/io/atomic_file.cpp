#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace wp {
namespace {

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string systemError(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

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

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) {
    error = "cannot write " + path + ": it is a folder";
    return false;
  }
  const std::string folder = folderOf(path);
  std::string pattern = path + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    error = systemError("cannot write " + path + " (temporary file in " + folder + ")");
    return false;
  }
  const std::string tmp(name.data());
  bool ok = writeAll(fd, contents);
  if (!ok) error = systemError("cannot write " + path);
  // mkstemp makes the file 0600; a painting is an ordinary document.
  if (ok && ::fchmod(fd, 0644) != 0) {
    ok = false;
    error = systemError("cannot write " + path);
  }
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    error = systemError("cannot write " + path + " (flush to disk)");
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    error = systemError("cannot write " + path);
  }
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    error = systemError("cannot write " + path);
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    return false;
  }
  // Make the rename itself durable.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return true;
}

bool readFile(const std::string& path, std::size_t maxBytes, std::string& contents,
              std::string& error) {
  // Without blocking: opening a FIFO (or a device) for reading waits for a writer, and a
  // painting could name one; it is refused below as not a regular file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = systemError("cannot open " + path);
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
