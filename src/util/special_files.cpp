#include "util/special_files.hpp"

#include <sys/stat.h>

#include "util/error.hpp"

namespace polydem {

namespace {

// What kind of special file the status describes, or "" for a regular file or a folder.
std::string special_kind(const struct stat& status) {
  if (S_ISFIFO(status.st_mode)) return "a pipe (FIFO)";
  if (S_ISSOCK(status.st_mode)) return "a socket";
  if (S_ISBLK(status.st_mode)) return "a block device";
  if (S_ISCHR(status.st_mode)) return "a character device";
  return "";
}

}  // namespace

void refuse_blocking_output(const std::string& path, const std::string& what) {
  struct stat status;
  if (::stat(path.c_str(), &status) != 0 || S_ISCHR(status.st_mode)) return;
  const std::string kind = special_kind(status);
  if (kind.empty()) return;
  throw Error(what + " '" + path + "' is " + kind +
              ": polydem would wait on it (a pipe waits for a reader, forever if none comes) or "
              "write into a device; give a regular file (or /dev/null)");
}

bool is_character_device(const std::string& path) {
  struct stat status;
  return ::stat(path.c_str(), &status) == 0 && S_ISCHR(status.st_mode);
}

void refuse_special_input(const std::string& path, const std::string& what) {
  struct stat status;
  if (::stat(path.c_str(), &status) != 0) return;
  const std::string kind = special_kind(status);
  if (kind.empty()) return;
  throw Error(what + " '" + path + "' is " + kind +
              ": polydem reads decks from regular files only (a pipe waits for a writer, forever "
              "if none comes; a device may never end)");
}

}  // namespace polydem
