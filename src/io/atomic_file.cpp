#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "util/error.hpp"

namespace polydem {

std::string temporary_path(const std::string& path) {
  struct stat status;
  if (::lstat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode) && !S_ISLNK(status.st_mode))
    throw Error("'" + path + "' is " +
                (S_ISDIR(status.st_mode) ? std::string("a folder")
                                         : std::string("not a regular file (a device, a pipe or a "
                                                       "socket)")) +
                ": polydem writes its output as a new file in its place; choose another name");
  return path + ".tmp";
}

namespace {

// fsync so that the data are on disk before the rename makes them the file of record; without
// it a crash of the machine (not just of polydem) could leave an empty file after the rename.
bool sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

}  // namespace

void commit_temporary(const std::string& temporary, const std::string& path, bool sync) {
  if (sync && !sync_file(temporary)) {
    const std::string reason = std::strerror(errno);
    discard_temporary(temporary);
    throw Error("cannot write '" + temporary + "': " + reason);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    discard_temporary(temporary);
    throw Error("cannot rename '" + temporary + "' to '" + path + "': " + reason);
  }
}

void discard_temporary(const std::string& temporary) { std::remove(temporary.c_str()); }

void write_file_atomically(const std::string& path, const void* data, std::size_t size,
                           const std::string& what) {
  const std::string temporary = temporary_path(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw Error("cannot create " + what + " '" + temporary + "': " + std::strerror(errno));
  const char* next = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t written = ::write(fd, next, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      // write() returns 0 or -1 with errno ENOSPC, EFBIG (file size limit), EIO...
      const std::string reason = written < 0 ? std::strerror(errno) : "nothing written";
      ::close(fd);
      discard_temporary(temporary);
      throw Error("cannot write " + what + " '" + temporary + "': " + reason + " (the old '" +
                  path + "' is kept)");
    }
    next += written;
    left -= static_cast<std::size_t>(written);
  }
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    discard_temporary(temporary);
    throw Error("cannot write " + what + " '" + temporary + "': " + reason + " (the old '" + path +
                "' is kept)");
  }
  commit_temporary(temporary, path);
}

}  // namespace polydem
