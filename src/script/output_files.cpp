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
  refuse_command_line_output(interpreter, path, what);
}

void refuse_deck_overwrite_if(const Interpreter& interpreter,
                              const std::function<bool(const std::string&)>& matches,
                              const std::string& what) {
  for (const std::string& deck : interpreter.decks_being_read())
    if (matches(deck))
      throw Error(what + " is the deck being read (" + deck +
                  "): writing it would destroy the deck; choose another file name");
}

namespace {

// The first of `files` that is `path`, or null (a pointer into `files`).
const OutputFile* same_as_one_of(const std::vector<OutputFile>& files, const std::string& path) {
  for (const OutputFile& file : files)
    if (same_file(path, file.path)) return &file;
  return nullptr;
}

}  // namespace

void refuse_reading_an_output(const Interpreter& interpreter, const std::string& path,
                              const std::string& what) {
  const std::vector<OutputFile> written = interpreter.files_being_written();  // a copy: kept
  if (const OutputFile* file = same_as_one_of(written, path))
    throw Error(what + " '" + path + "' is " + file->what +
                ", which polydem is writing: it holds polydem's output, not a deck");
}

void refuse_command_line_output(const Interpreter& interpreter, const std::string& path,
                                const std::string& what) {
  if (const OutputFile* file = same_as_one_of(interpreter.command_line_outputs(), path))
    throw Error(what + " '" + path + "' is " + file->what +
                ", which polydem is writing already: choose another file name");
}

}  // namespace polydem::script
