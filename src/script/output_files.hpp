#pragma once
// Output files that must not collide with the files being read or written: an output file
// that is a deck being read would truncate the deck under the interpreter's feet (`log d.in`
// inside d.in), and two writers of one file would interleave their bytes. Commands that open
// an output file ask here first; the error names both.
#include <functional>
#include <string>

namespace polydem {
class Log;
}

namespace polydem::script {

class Interpreter;

// Throws polydem::Error when `path` is a deck being read:
//   "<what> 'd.in' is the deck being read (d.in): choose another file name"
void refuse_deck_overwrite(const Interpreter& interpreter, const std::string& path,
                           const std::string& what);

// The same for a family of files (a dump's snapshots): `matches(deck)` says whether the deck's
// path is one of them; `what` names the family.
void refuse_deck_overwrite_if(const Interpreter& interpreter,
                              const std::function<bool(const std::string&)>& matches,
                              const std::string& what);

}  // namespace polydem::script
