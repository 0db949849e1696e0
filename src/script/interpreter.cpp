#include "script/interpreter.hpp"

#include <sstream>
#include <stdexcept>

#include "io/thermo_writer.hpp"
#include "script/deck_text.hpp"
#include "script/evaluator.hpp"
#include "script/substitution.hpp"
#include "script/sweep_variables.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/special_files.hpp"
#include "util/suggest.hpp"

namespace polydem::script {

namespace {

// Index of the first line `label NAME`. Lines that cannot be split (unbalanced quotes) are
// not labels; their error belongs to the moment they run.
std::size_t find_label(const std::vector<DeckLine>& lines, const std::string& label,
                       const std::string& file) {
  for (std::size_t index = 0; index < lines.size(); ++index) {
    try {
      std::vector<std::string> words = split_words(strip_comment(lines[index].text));
      if (words.size() >= 2 && words[0] == "label" && words[1] == label) return index;
    } catch (const Error&) {
      continue;
    }
  }
  throw Error("label '" + label + "' not found in " + file);
}

// The first blank-separated word, if it is plainly a command name. It lets errors found before
// the line is split (quotes, substitution) still name the command.
std::string plain_first_word(const std::string& line) {
  std::istringstream words(line);
  std::string first;
  words >> first;
  if (first.find_first_of("$#'\"") != std::string::npos) return "";
  return first;
}

// Runs `body`, prefixing any error's message with `prefix`. Errors other than polydem::Error
// are bugs; they keep their kind (std::runtime_error) but still learn where they happened.
template <typename Body>
void with_error_prefix(const std::string& prefix, Body&& body) {
  try {
    body();
  } catch (const Error& error) {
    throw Error(prefix + error.what());
  } catch (const std::exception& error) {
    throw std::runtime_error(prefix + error.what());
  }
}

class NestingGuard {
public:
  explicit NestingGuard(int& nesting) : nesting_(nesting) {
    if (++nesting_ > kMaxNesting) {
      --nesting_;
      throw Error("include files and if commands nested more than " + std::to_string(kMaxNesting) +
                  " levels deep");
    }
  }
  ~NestingGuard() { --nesting_; }
  NestingGuard(const NestingGuard&) = delete;
  NestingGuard& operator=(const NestingGuard&) = delete;

private:
  int& nesting_;
};

}  // namespace

std::optional<Echo> echo_from_word(const std::string& word) {
  if (word == "none") return Echo::none;
  if (word == "screen") return Echo::screen;
  if (word == "log") return Echo::log;
  if (word == "both") return Echo::both;
  return std::nullopt;
}

Interpreter::Interpreter(const Registry& registry, Simulation& sim, Log& log,
                         InterpreterOptions options)
    : registry_(registry), sim_(sim), log_(log), options_(options) {}

void Interpreter::run_file(const std::string& path) {
  // The deck of -in may be a pipe the shell made with its writer (`-in <(sed ... in.drained)`),
  // as standard input may.
  run_text(read_file(path, "deck file", /*regular_only=*/false), path);
}

void Interpreter::run_text(const std::string& text, const std::string& name) {
  Frame frame{name, split_lines(checked_deck_text(text, name, text_limits()))};
  run_frame(frame);
}

std::string Interpreter::read_file(const std::string& path, const std::string& what,
                                   bool regular_only) const {
  refuse_reading_an_output(*this, path, what);
  if (regular_only) refuse_special_input(path, what);
  return read_deck_file(path, what, text_limits());
}

DeckTextLimits Interpreter::text_limits() const {
  return {options_.max_line_length, kMaxDeckFileSize};
}

void Interpreter::run_frame(Frame& frame) {
  NestingGuard guard(nesting_);
  frames_.push_back(&frame);
  try {
    while (frame.next < frame.lines.size() && !quit_requested_) {
      // A copy: `jump FILE` replaces frame.lines while this line runs.
      DeckLine line = frame.lines[frame.next++];
      frame.line_number = line.number;
      with_error_prefix(frame.name + ":" + std::to_string(line.number) + ": ",
                        [&] { execute(line.text); });
    }
  } catch (...) {
    frames_.pop_back();
    throw;
  }
  frames_.pop_back();
}

void Interpreter::run_command(const std::string& line) {
  if (quit_requested_) return;
  NestingGuard guard(nesting_);
  execute(line);
}

void Interpreter::execute(const std::string& raw_line) {
  if (raw_line.find_first_not_of(" \t\r\n\f\v") == std::string::npos) return;
  count_command();
  echo_line(raw_line);
  std::string name = plain_first_word(raw_line);
  if (registry_.find(name) == nullptr) {
    dispatch(raw_line);  // unknown or computed command name: dispatch() names it in errors
    return;
  }
  with_error_prefix(name + ": ", [&] { dispatch(raw_line); });
}

void Interpreter::dispatch(const std::string& raw_line) {
  Evaluator evaluator(variables_, sim_, options_.max_references);
  const std::string stripped = strip_comment(raw_line);
  std::string line =
      script::substitute(stripped, evaluator, Quotes::respect, options_.max_line_length);
  // As LAMMPS: a line that substitution changed is echoed again, as it runs.
  if (line != stripped) echo_line(line.substr(0, line.find_last_not_of(" \t\r\n\f\v") + 1));
  Args words = split_words(line);
  if (words.empty()) return;
  const Command* command = registry_.find(words[0]);
  if (command == nullptr)
    throw Error("unknown command '" + words[0] + "'" +
                available_words(words[0], registry_.names()));
  Args args(words.begin() + 1, words.end());
  Context context{*this, sim_, log_};
  command_ = words[0];
  if (words[0] == plain_first_word(raw_line)) {
    command->execute(context, args);
  } else {
    // The name came from a substitution, so execute() could not add it to errors.
    with_error_prefix(words[0] + ": ", [&] { command->execute(context, args); });
  }
}

void Interpreter::count_command() {
  ++commands_executed_;
  if (options_.max_commands > 0 && commands_executed_ > options_.max_commands) {
    throw Error("more than " + std::to_string(options_.max_commands) +
                " commands run: the command limit of this run was reached");
  }
}

void Interpreter::echo_line(const std::string& raw_line) {
  if (echo_ == Echo::screen || echo_ == Echo::both) log_.screen_line(raw_line);
  if (echo_ == Echo::log || echo_ == Echo::both) log_.file_line(raw_line);
}

Interpreter::Frame& Interpreter::current_frame(const std::string& what) {
  if (frames_.empty()) throw Error(what + " needs a deck file to act on");
  return *frames_.back();
}

double Interpreter::evaluate(const std::string& expression) {
  return Evaluator(variables_, sim_, options_.max_references).evaluate(expression);
}

std::string Interpreter::substitute(const std::string& text) {
  Evaluator evaluator(variables_, sim_, options_.max_references);
  return script::substitute(text, evaluator, Quotes::ignore, options_.max_line_length);
}

void Interpreter::include(const std::string& path) {
  require_file_access("include");
  Frame frame{path, split_lines(read_file(path, "include file", /*regular_only=*/true))};
  run_frame(frame);
}

void Interpreter::jump(const std::string& file, const std::string& label) {
  if (skip_next_jump_) {
    skip_next_jump_ = false;
    return;
  }
  Frame& frame = current_frame("jump");
  if (file == "SELF") {
    frame.next = label.empty() ? 0 : find_label(frame.lines, label, frame.name) + 1;
    return;
  }
  require_file_access("jump to a file");
  std::vector<DeckLine> lines = split_lines(read_file(file, "jump file", /*regular_only=*/true));
  std::size_t next = label.empty() ? 0 : find_label(lines, label, file) + 1;
  frame.name = file;
  frame.lines = std::move(lines);
  frame.next = next;
}

void Interpreter::next(const std::vector<std::string>& names) {
  if (names.empty()) throw Error("next needs at least one variable name");
  if (names_sweep_variable(variables_, names)) {
    if (!next_in_sweep(variables_, *universe_, names)) skip_next_jump_ = true;
    return;
  }
  for (const std::string& name : names) {
    if (!variables_.advance(name)) skip_next_jump_ = true;
  }
}

void Interpreter::quit(int status) {
  quit_requested_ = true;
  exit_status_ = status;
}

void Interpreter::warning(const std::string& text) {
  std::string where;
  if (!frames_.empty())
    where = frames_.back()->name + ":" + std::to_string(frames_.back()->line_number) + ": ";
  if (!command_.empty()) where += command_ + ": ";
  log_.warning(where + text);
}

std::vector<std::string> Interpreter::decks_being_read() const {
  std::vector<std::string> names;
  for (const Frame* frame : frames_) names.push_back(frame->name);
  return names;
}

std::vector<OutputFile> Interpreter::files_being_written() const {
  std::vector<OutputFile> files = command_line_outputs_;
  if (log_.has_file()) files.push_back({"the log file", log_.file_path()});
  const auto* thermo = dynamic_cast<const ThermoWriter*>(sim_.find_writer(ThermoWriter::kId));
  if (thermo && thermo->table()) files.push_back({"the thermo table", thermo->table()->path()});
  return files;
}

void Interpreter::require_file_access(const std::string& what) const {
  if (!options_.allow_file_access) {
    throw Error(what + " is disabled: this interpreter may not access files");
  }
}

}  // namespace polydem::script
