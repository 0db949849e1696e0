#include "script/output_files.hpp"

#include "io/files.hpp"
#include "script/interpreter.hpp"
#include "util/error.hpp"

namespace polydem::script {

void refuse_deck_overwrite(const Interpreter& interpreter, const std::string& path,
                           const std::string& what) {
  refuse_deck_overwrite_if(
      interpreter, [&](const std::string& deck) { return same_file(path, deck); },
      what + " '" + path + "'");
}

void refuse_deck_overwrite_if(const Interpreter& interpreter,
                              const std::function<bool(const std::string&)>& matches,
                              const std::string& what) {
  for (const std::string& deck : interpreter.decks_being_read())
    if (matches(deck))
      throw Error(what + " is the deck being read (" + deck +
                  "): writing it would destroy the deck; choose another file name");
}

}  // namespace polydem::script
