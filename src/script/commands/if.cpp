// if COND then CMD [CMD ...] [elif COND then CMD [CMD ...]] ... [else CMD [CMD ...]]
// The condition and the commands are quoted on the deck line, so they reach this command
// unsubstituted: the condition is substituted and evaluated here, and each command goes
// through the interpreter as a line of its own, when it runs.
#include <vector>

#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage =
    "if COND then CMD [CMD ...] [elif COND then CMD ...] ... [else CMD [CMD ...]]";

struct Branch {
  bool has_condition = true;  // false for else
  std::string condition;
  std::vector<std::string> commands;
};

bool is_branch_word(const std::string& word) { return word == "elif" || word == "else"; }

// Commands from args[pos] up to the next elif/else; moves pos past them.
std::vector<std::string> take_commands(const Args& args, std::size_t& pos, const char* after) {
  std::vector<std::string> commands;
  while (pos < args.size() && !is_branch_word(args[pos])) commands.push_back(args[pos++]);
  if (commands.empty()) throw Error(std::string("'") + after + "' needs at least one command");
  return commands;
}

// Reads every branch before running any, so that a malformed if fails as a whole.
std::vector<Branch> parse_branches(const Args& args) {
  std::vector<Branch> branches;
  std::size_t pos = 0;
  bool conditional = true;  // the next branch is if/elif, not else
  while (pos < args.size()) {
    Branch branch;
    if (conditional) {
      branch.condition = args[pos++];
      if (pos >= args.size() || args[pos] != "then") {
        throw Error("expected 'then' after the condition \"" + branch.condition + "\": " + kUsage);
      }
      branch.commands = take_commands(args, ++pos, "then");
    } else {
      branch.has_condition = false;
      branch.commands = take_commands(args, pos, "else");
    }
    branches.push_back(std::move(branch));
    if (pos < args.size()) {
      if (!branches.back().has_condition) {
        throw Error("'" + args[pos] + "' after 'else': else must be the last branch");
      }
      conditional = args[pos++] == "elif";
      if (pos >= args.size()) throw Error("'" + args[pos - 1] + "' needs more words: " + kUsage);
    }
  }
  return branches;
}

void execute_if(Context& context, const Args& args) {
  require_args(args, 3, kUsage);
  Interpreter& interpreter = context.interpreter;
  for (const Branch& branch : parse_branches(args)) {
    if (branch.has_condition &&
        interpreter.evaluate(interpreter.substitute(branch.condition)) == 0.0) {
      continue;
    }
    for (const std::string& command : branch.commands) interpreter.run_command(command);
    return;
  }
}

}  // namespace

void register_command_if(Registry& registry) {
  registry.add(
      {"if", "run commands when a condition is true, with elif and else branches", execute_if});
}

}  // namespace polydem::script
