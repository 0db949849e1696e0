#pragma once
// Files polydem would block on, refused with a clear error before they are opened: opening a
// pipe (FIFO) waits for a process at its other end, forever if none comes, a socket cannot be
// opened as a file, and a block device is a disk.
#include <string>

namespace polydem {

// For an output (a log, a print file, a thermo table, the command line's files): throws
// polydem::Error naming `what` ("the log file") and `path` when `path` is a pipe, a socket or a
// block device, also through a link. Regular files and character devices (/dev/null, a
// terminal) are written as they always were; a path that does not exist is created.
void refuse_blocking_output(const std::string& path, const std::string& what);

// True when `path` is (or links to) a character device: /dev/null, a terminal.
bool is_character_device(const std::string& path);

// For a deck that `include` or `jump FILE` reads: throws polydem::Error unless `path` is a
// regular file (or does not exist: the open then says so). A pipe would wait for a writer, a
// device (/dev/zero, /dev/tty) never ends or waits for a person.
void refuse_special_input(const std::string& path, const std::string& what);

}  // namespace polydem
