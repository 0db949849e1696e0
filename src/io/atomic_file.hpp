#pragma once
// Atomic replacement of output files: write the new content to a temporary file next to PATH,
// make it durable, then rename it over PATH. rename() within one folder is atomic on POSIX, so a
// reader (ParaView polling a .pvd, a later read_restart) sees either the old file or the new
// one, never a half written one, even when polydem is killed in the middle of a write.
//
// The temporary is a new file, PATH.tmp.PID.RANDOM (the process id, then 8 random hex digits),
// created with O_CREAT | O_EXCL | O_NOFOLLOW: a name that exists already, also as a link, is
// never opened, and another name is tried. So a link planted under a name polydem might use
// (the PATH.tmp of earlier versions) cannot make polydem write into the file it points to, and
// two writers of one PATH (two partitions, two processes) never share a temporary: each renames
// its own complete file, and the last rename wins.
#include <cstddef>
#include <string>

namespace polydem {

// A temporary file for the content that is to replace `target`, removed when destroyed unless
// committed.
class TemporaryFile {
public:
  // Creates the temporary (mode 0666 less the umask, as any new file). Throws polydem::Error
  // naming `what` ("restart file") and `target` when `target` exists and is not a regular file
  // (or a link): the rename would replace a device such as /dev/null, a pipe or a socket by
  // polydem's file, so that is refused before anything is written; and when the temporary cannot
  // be created.
  TemporaryFile(std::string target, std::string what);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  // Writes all `size` bytes, checking every write. On a failure (a full disk, a file size
  // limit) the temporary is removed and a polydem::Error names the target and the reason.
  void write(const void* data, std::size_t size);
  void write(const std::string& text) { write(text.data(), text.size()); }

  // Flushes the temporary to disk (fsync) and renames it over the target. On failure the
  // temporary is removed and a polydem::Error names the target; the target is then unchanged.
  // With `sync` false the fsync is left out: the rename still keeps a killed or failed write
  // from leaving a partial file under the target, but not a crash of the machine (for files
  // that a later write replaces or that are cheap to lose, such as dump snapshots: an fsync
  // costs about 15 ms here).
  void commit(bool sync = true);
  // The same, but the file stays open: returns its descriptor (the file is now the target), for
  // a writer that goes on changing it in place (the .pvd); the caller closes it.
  int commit_keeping_open(bool sync = true);

private:
  [[noreturn]] void fail(const std::string& reason);
  void rename_over_target();
  std::string target_;
  std::string what_;
  std::string path_;
  int fd_ = -1;
  bool committed_ = false;
};

// Throws polydem::Error when `path` exists and is neither a regular file nor a link (a folder,
// a device, a pipe, a socket): polydem's output would replace it.
void refuse_replacing_a_special_file(const std::string& path);

// Writes `size` bytes to a TemporaryFile of `path`, then commits it (with an fsync). On any
// failure (a full disk, a file size limit) the temporary is removed, `path` is unchanged and a
// polydem::Error names the file (as `what`, "restart file") and the reason.
void write_file_atomically(const std::string& path, const void* data, std::size_t size,
                           const std::string& what);

}  // namespace polydem
