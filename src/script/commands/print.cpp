// print TEXT [screen yes|no] [file FILE] [append FILE]
#include <fstream>

#include "io/files.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/output_files.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/special_files.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "print TEXT [screen yes|no] [file FILE] [append FILE]";

void write_to_file(const std::string& path, bool append, const std::string& text) {
  refuse_blocking_output(path, "the print file");
  ensure_parent_directory(path);  // as every other writer
  std::ofstream file(path, append ? std::ios::app : std::ios::trunc);
  if (!file) throw Error("cannot open '" + path + "' for writing");
  file << text << '\n';
  file.close();  // the write reaches the disk (a full disk fails here, not in the destructor)
  if (file.fail()) throw Error("cannot write to '" + path + "'");
}

void execute_print(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  Keywords keywords(args, 1, {{"screen", 1}, {"file", 1}, {"append", 1}});
  if (keywords.has("file") && keywords.has("append")) {
    throw Error("give either 'file' or 'append', not both");
  }
  bool to_screen = parse_yes_no(keywords.word("screen", "yes"), "screen");
  // The text was quoted, so the line's substitution left it alone: substitute now, with the
  // values of this moment (LAMMPS does the same).
  std::string text = context.interpreter.substitute(args[0]);
  if (keywords.has("file") || keywords.has("append")) {
    context.interpreter.require_file_access("print to a file");
    bool append = keywords.has("append");
    const std::string path = keywords.word(append ? "append" : "file", "");
    refuse_deck_overwrite(context.interpreter, path, "the print file");
    write_to_file(path, append, text);
  }
  if (to_screen) {
    context.log.line(text);
  } else {
    context.log.file_line(text);
  }
}

}  // namespace

void register_command_print(Registry& registry) {
  registry.add({"print", "print a text, variables substituted, to the screen, the log or a file",
                execute_print});
}

}  // namespace polydem::script
