#pragma once
// The deck interpreter: reads logical lines (lexer.hpp), substitutes variables outside quotes
// (substitution.hpp), and hands the words to the command the first word names (registry.hpp).
// It owns the deck's variables and the control flow that commands ask for (include, jump,
// next, quit); it is not itself any command: those live in script/commands/, one file each.
//
// Errors: a polydem::Error thrown while a line runs comes out as
//   FILE:LINE: COMMAND: message            e.g. in.main:6: shear: unknown keyword 'strian'
//   FILE:LINE: unknown command 'xyz'
// and an error inside an included file keeps the whole chain, outermost first:
//   in.main:5: include: language_included.in:1: print: undefined variable 'a'
// Commands run by `if` add the if: in.main:9: if: print: undefined variable 'x'.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "script/deck_text.hpp"
#include "script/lexer.hpp"
#include "script/output_files.hpp"
#include "script/registry.hpp"
#include "script/universe.hpp"
#include "script/variables.hpp"

namespace polydem::script {

// Where the interpreter echoes each line before running it (the `echo` command, `-echo`).
enum class Echo { none, screen, log, both };
std::optional<Echo> echo_from_word(const std::string& word);  // none|screen|log|both

// Include files and if commands nested deeper than this are an error, so that a deck that
// includes itself, or a string variable that runs itself through `if`, stops cleanly.
constexpr int kMaxNesting = 64;

struct InterpreterOptions {
  // False makes include, jump FILE, log FILE and print file/append errors (fuzzing, sandboxes).
  bool allow_file_access = true;
  // Lines run before the run stops with an error; 0: no limit. An endless label/jump loop is
  // a valid deck, so only a caller that must finish (the fuzzer) sets a limit.
  long max_commands = 0;
  // Longest line after substitution.
  std::size_t max_line_length = std::size_t{1} << 20;
  // Variable references resolved by one evaluation (see evaluator.hpp); 0: no limit.
  long max_references = 1000000;
};

class Interpreter {
public:
  Interpreter(const Registry& registry, Simulation& sim, Log& log, InterpreterOptions options = {});
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // ---- running decks ----
  // A deck file; the path is relative to the working directory. Throws polydem::Error.
  void run_file(const std::string& path);
  // Deck text, reported in errors as the file `name`.
  void run_text(const std::string& text, const std::string& name);
  // One command line as if it stood on the current line (the commands of `if`). Does nothing
  // once quit was requested.
  void run_command(const std::string& line);

  // ---- for commands ----
  Variables& variables() { return variables_; }
  const Variables& variables() const { return variables_; }
  double evaluate(const std::string& expression);
  // ${NAME} and $(EXPR) everywhere in `text`, quotes or not (print text, if conditions).
  std::string substitute(const std::string& text);
  void include(const std::string& path);
  // Continues at the line after `label NAME` in this file (file "SELF") or in another file,
  // which then replaces the current one, as in LAMMPS. An empty label means the file's start.
  // Skipped once after a `next` exhausted a variable, so that loops end.
  void jump(const std::string& file, const std::string& label);
  // Advances index/loop variables, or the universe/uloop variables of a sweep
  // (sweep_variables.hpp); an exhausted one is deleted and the next jump is skipped.
  void next(const std::vector<std::string>& names);
  // The partitions of this run (-partition); one partition unless main() sets others.
  Universe& universe() { return *universe_; }
  void set_universe(std::shared_ptr<Universe> universe) { universe_ = std::move(universe); }
  // Stops the run after the current command; main() exits with `status`.
  void quit(int status);
  void set_echo(Echo echo) { echo_ = echo; }
  Echo echo() const { return echo_; }
  // "WARNING: FILE:LINE: COMMAND: text" (the command running now) to the screen and the log.
  void warning(const std::string& text);
  // Throws polydem::Error "<what> is disabled: ..." when file access is not allowed.
  void require_file_access(const std::string& what) const;
  // The names of the deck files being read now, outermost first (the main deck, includes).
  std::vector<std::string> decks_being_read() const;
  // Whether the simulation's state was read from a restart file (read_restart, since the last
  // clear): a dump or a thermo table declared then continues its file by default, as a resume
  // deck means it to.
  void set_state_from_restart(bool from_restart) { state_from_restart_ = from_restart; }
  bool state_from_restart() const { return state_from_restart_; }
  // The files the command line made polydem write (script/command_line.hpp:
  // command_line_outputs), set by main().
  void set_command_line_outputs(std::vector<OutputFile> files) {
    command_line_outputs_ = std::move(files);
  }
  const std::vector<OutputFile>& command_line_outputs() const { return command_line_outputs_; }
  // Every file being written that a deck must not be read from: the command line's outputs,
  // the log file now open and the thermo table.
  std::vector<OutputFile> files_being_written() const;

  // ---- state ----
  bool quit_requested() const { return quit_requested_; }
  int exit_status() const { return exit_status_; }
  long commands_executed() const { return commands_executed_; }
  const Registry& registry() const { return registry_; }
  const InterpreterOptions& options() const { return options_; }

private:
  struct Frame {
    std::string name;
    std::vector<DeckLine> lines;
    std::size_t next = 0;  // index of the next line to run
    int line_number = 0;   // of the line running now, for warnings
  };

  void run_frame(Frame& frame);
  // A deck file's text, read within the line limit (script/deck_text.hpp).
  // `regular_only`: refuse a pipe or a device (include, jump FILE) before opening it.
  std::string read_file(const std::string& path, const std::string& what, bool regular_only) const;
  DeckTextLimits text_limits() const;
  void execute(const std::string& raw_line);
  void dispatch(const std::string& line);
  void count_command();
  void echo_line(const std::string& raw_line);
  Frame& current_frame(const std::string& what);

  const Registry& registry_;
  Simulation& sim_;
  Log& log_;
  InterpreterOptions options_;
  Variables variables_;
  std::shared_ptr<Universe> universe_ = std::make_shared<Universe>();
  std::vector<OutputFile> command_line_outputs_;
  std::vector<Frame*> frames_;  // the files being run, outermost first
  int nesting_ = 0;             // include and if levels now open
  std::string command_;         // the command running now (for warnings)
  Echo echo_ = Echo::log;
  bool skip_next_jump_ = false;
  bool state_from_restart_ = false;
  bool quit_requested_ = false;
  int exit_status_ = 0;
  long commands_executed_ = 0;
};

}  // namespace polydem::script
