#pragma once
// A small text file that several processes change one at a time, under an exclusive advisory
// lock (flock). It is how the partitions of a `-partition` run share their handout of sweep
// members (script/universe.hpp): each process opens the file, waits for the lock, reads the
// text, writes the changed text and releases the lock, so no two processes ever see the same
// state. flock works across processes on one machine and, on Linux, across the nodes of a
// cluster on NFS (where the kernel maps it to NFS byte-range locks) and on Lustre or GPFS
// mounted with locking on. Each call opens the file anew, so threads of one process exclude one
// another as well (a flock belongs to an open file, not to a process).
#include <functional>
#include <string>

namespace polydem {

// Opens `path` (creating it, empty, if needed), waits for the exclusive lock, reads the whole
// text, calls `update(text)` and, when it returns a different text, writes that text in place
// and flushes it to the file system (fsync) before the lock is released. Whatever `update` does
// besides (append a line to a log) is therefore serialised with every other update of the file.
// If `update` throws, the file is unchanged and the exception passes on. Throws polydem::Error
// naming the file when it cannot be opened, locked (a file system without locks), read or
// written, and when `path` is a link (symbolic or hard) or not a regular file (a pipe would
// block): the file is only ever one that has no other name.
void update_locked_file(const std::string& path,
                        const std::function<std::string(const std::string&)>& update);

}  // namespace polydem
