#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <utility>

#include "util/error.hpp"

namespace polydem {

namespace {

// Names tried before giving up: each is new (8 random hex digits), so more than one attempt is
// needed only when a name exists already, a leftover of a killed writer or a planted link.
constexpr int kNameAttempts = 100;

std::string random_hex_digits() {
  std::random_device entropy;
  char digits[16];
  std::snprintf(digits, sizeof digits, "%08x", static_cast<unsigned>(entropy()));
  return digits;
}

// " (the old 'PATH' is kept)" when there is one.
std::string old_file_kept(const std::string& path) {
  struct stat status;
  return ::lstat(path.c_str(), &status) == 0 ? " (the old '" + path + "' is kept)" : "";
}

}  // namespace

void refuse_replacing_a_special_file(const std::string& path) {
  struct stat status;
  if (::lstat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode) && !S_ISLNK(status.st_mode))
    throw Error("'" + path + "' is " +
                (S_ISDIR(status.st_mode) ? std::string("a folder")
                                         : std::string("not a regular file (a device, a pipe or a "
                                                       "socket)")) +
                ": polydem writes its output as a new file in its place; choose another name");
}

TemporaryFile::TemporaryFile(std::string target, std::string what)
    : target_(std::move(target)), what_(std::move(what)) {
  refuse_replacing_a_special_file(target_);
  const std::string stem = target_ + ".tmp." + std::to_string(::getpid()) + ".";
  int error = 0;
  for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
    path_ = stem + random_hex_digits();
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    error = errno;
    if (error != EEXIST && error != EINTR) break;
  }
  throw Error("cannot create " + what_ + " '" + target_ + "': no new temporary file " + stem +
              "* can be made in its folder: " + std::strerror(error));
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !path_.empty()) ::unlink(path_.c_str());
}

void TemporaryFile::fail(const std::string& reason) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
  committed_ = true;  // nothing left to remove
  throw Error("cannot write " + what_ + " '" + target_ + "': " + reason + old_file_kept(target_));
}

void TemporaryFile::write(const void* data, std::size_t size) {
  const char* next = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t written = ::write(fd_, next, left);
    if (written < 0 && errno == EINTR) continue;
    // write() returns 0 or -1 with errno ENOSPC, EFBIG (file size limit), EIO...
    if (written <= 0) fail(written < 0 ? std::strerror(errno) : "nothing written");
    next += written;
    left -= static_cast<std::size_t>(written);
  }
}

void TemporaryFile::commit(bool sync) {
  // fsync so that the data are on disk before the rename makes them the file of record; without
  // it a crash of the machine (not just of polydem) could leave an empty file after the rename.
  if (sync && ::fsync(fd_) != 0) fail(std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(std::strerror(errno));  // an NFS write-back error shows here
  rename_over_target();
}

int TemporaryFile::commit_keeping_open(bool sync) {
  if (sync && ::fsync(fd_) != 0) fail(std::strerror(errno));
  rename_over_target();
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void TemporaryFile::rename_over_target() {
  if (std::rename(path_.c_str(), target_.c_str()) != 0)
    fail(std::string("cannot rename its temporary '") + path_ +
         "' over it: " + std::strerror(errno));
  committed_ = true;
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size,
                           const std::string& what) {
  TemporaryFile file(path, what);
  file.write(data, size);
  file.commit();
}

}  // namespace polydem
