#pragma once
// Atomic replacement of output files: write the new content to PATH.tmp, make it durable, then
// rename it over PATH. rename() within one folder is atomic on POSIX, so a reader (ParaView
// polling a .pvd, a later read_restart) sees either the old file or the new one, never a half
// written one, even when polydem is killed in the middle of a write.
#include <cstddef>
#include <string>

namespace polydem {

// The temporary file a write of `path` goes to. Throws polydem::Error when `path` exists and is
// not a regular file (or a link): the rename would replace a device such as /dev/null, a pipe
// or a socket by polydem's file, so that is refused before anything is written.
std::string temporary_path(const std::string& path);

// Flushes `temporary` to disk (fsync) and renames it over `path`. On failure the temporary is
// removed and a polydem::Error names both files; `path` is then unchanged. With `sync` false
// the fsync is left out: the rename still keeps a killed or failed write from leaving a partial
// file under `path`, but not a crash of the machine (for files that a later write replaces or
// that are cheap to lose, such as dump snapshots: an fsync costs about 15 ms here).
void commit_temporary(const std::string& temporary, const std::string& path, bool sync = true);

// Removes `temporary` if it exists (after a failed write), ignoring errors.
void discard_temporary(const std::string& temporary);

// Writes `size` bytes to temporary_path(path), checking every write, then commits it. On any
// failure (a full disk, a file size limit) the temporary is removed, `path` is unchanged and a
// polydem::Error names the file (as `what`, "restart file") and the reason.
void write_file_atomically(const std::string& path, const void* data, std::size_t size,
                           const std::string& what);

}  // namespace polydem
