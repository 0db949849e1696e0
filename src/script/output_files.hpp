#pragma once
// Output files that must not collide with the files being read or written: an output file
// that is a deck being read would truncate the deck under the interpreter's feet (`log d.in`
// inside d.in), and two writers of one file would interleave their bytes. Commands that open
// an output file ask here first; the error names both.
#include <functional>
#include <string>
#include <vector>

namespace polydem {
class Log;
}

namespace polydem::script {

class Interpreter;

// A file polydem writes, and what it is ("the screen file", "the log file of partition 1", ...).
struct OutputFile {
  std::string what;
  std::string path;
  std::string origin;  // for the command line's: the flag that names it ("-plog lg")
};

// Throws polydem::Error when `path` is a deck being read:
//   "<what> 'd.in' is the deck being read (d.in): choose another file name"
// or one of the command line's outputs (refuse_command_line_output).
void refuse_deck_overwrite(const Interpreter& interpreter, const std::string& path,
                           const std::string& what);

// The same for a family of files (a dump's snapshots): `matches(deck)` says whether the deck's
// path is one of them; `what` names the family.
void refuse_deck_overwrite_if(const Interpreter& interpreter,
                              const std::function<bool(const std::string&)>& matches,
                              const std::string& what);

// Throws polydem::Error when `path`, about to be read as a deck (the main deck, `include`,
// `jump FILE`), is a file polydem is writing (Interpreter::files_being_written): the log, a
// screen file, the thermo table. Reading it would read what polydem wrote, or an emptied file.
//   "include file 'log.polydem' is the log file, which polydem is writing: ..."
void refuse_reading_an_output(const Interpreter& interpreter, const std::string& path,
                              const std::string& what);

// Throws polydem::Error when `path`, about to be opened for writing as `what`, is a file of
// the command line's output (a screen file, the partitions' files): two writers would mix their
// lines.
void refuse_command_line_output(const Interpreter& interpreter, const std::string& path,
                                const std::string& what);

}  // namespace polydem::script
