#include "util/locked_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/error.hpp"

namespace polydem {

namespace {

std::string system_message() { return std::strerror(errno); }

// The open file; closing it releases its flock.
class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

private:
  int fd_;
};

void lock_exclusive(int fd, const std::string& path) {
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    throw Error("cannot lock '" + path + "': " + system_message() +
                " (the file system does not support file locks: run from a directory on one"
                " that does)");
  }
}

std::string read_all(int fd, const std::string& path) {
  std::string text;
  char buffer[4096];
  off_t offset = 0;
  while (true) {
    ssize_t count = ::pread(fd, buffer, sizeof buffer, offset);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) throw Error("cannot read '" + path + "': " + system_message());
    if (count == 0) return text;
    text.append(buffer, static_cast<std::size_t>(count));
    offset += count;
  }
}

// Writes the new text over the old one, then cuts the file to its length: a process killed in
// between leaves the new text followed by old bytes, never an empty file.
void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t written = 0;
  while (written < text.size()) {
    ssize_t count =
        ::pwrite(fd, text.data() + written, text.size() - written, static_cast<off_t>(written));
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) throw Error("cannot write '" + path + "': " + system_message());
    written += static_cast<std::size_t>(count);
  }
  if (::ftruncate(fd, static_cast<off_t>(text.size())) != 0 || ::fsync(fd) != 0) {
    throw Error("cannot write '" + path + "': " + system_message());
  }
}

}  // namespace

void update_locked_file(const std::string& path,
                        const std::function<std::string(const std::string&)>& update) {
  // O_NOFOLLOW: a link under the file's name (planted in a shared folder, the name being known)
  // must not make polydem write into the file it points to; a hard link is refused too.
  FileDescriptor file(::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (file.get() < 0 && errno == ELOOP)
    throw Error("'" + path +
                "' is a link: polydem does not follow it (it would write into the "
                "file it points to); remove it");
  if (file.get() < 0) throw Error("cannot open '" + path + "': " + system_message());
  struct stat status;
  if (::fstat(file.get(), &status) != 0)
    throw Error("cannot open '" + path + "': " + system_message());
  if (!S_ISREG(status.st_mode) || status.st_nlink != 1)
    throw Error("'" + path + "' is " +
                (S_ISREG(status.st_mode) ? std::string("a file with another name (a hard link)")
                                         : std::string("not a regular file")) +
                ": polydem does not write into it; remove it");
  lock_exclusive(file.get(), path);
  std::string old_text = read_all(file.get(), path);
  std::string new_text = update(old_text);
  if (new_text != old_text) write_all(file.get(), new_text, path);
}

}  // namespace polydem
