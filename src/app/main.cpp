// polydem: runs a deck. The work is all in the library; main() turns the command line into an
// interpreter run, and any error into one line "ERROR: <message>" on stderr (and in the log)
// with exit status 1 -- never a stack trace or an abort.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "app/partitions.hpp"
#include "io/files.hpp"
#include "script/command_line.hpp"
#include "script/deck_text.hpp"
#include "script/interpreter.hpp"
#include "script/manual.hpp"
#include "script/registry.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace {

using polydem::script::CommandLine;
using polydem::script::Registry;

const char* const kUsage =
    "Usage: polydem [-in DECK] [-var NAME VALUE ...] [-log FILE|none]\n"
    "               [-echo none|screen|log|both] [-screen FILE|none] [-h [COMMAND]]\n"
    "       mpirun -np M polydem -partition Mx1 -in DECK [-plog FILE|none] [-pscreen FILE|none]\n"
    "  -in DECK      the deck to run (default: read it from standard input)\n"
    "  -var NAME V.. define an index variable before the deck runs (repeatable); the deck's\n"
    "                own `variable NAME index ...` then keeps this value\n"
    "  -log FILE     the log file (default log.polydem); none: no log file\n"
    "  -echo WHERE   where each command is echoed: none, screen, log (default) or both\n"
    "  -screen FILE  the screen output to FILE; none: nothing on the screen (errors still go\n"
    "                to stderr)\n"
    "  -partition Mx1  M partitions, one process each (under mpirun or srun), each running\n"
    "                the deck as its own simulation: logs log.polydem.K, screens screen.K\n"
    "  -plog FILE    the partitions' logs FILE.K; -pscreen FILE: their screens FILE.K\n"
    "  -h [COMMAND]  this help, or the manual page of COMMAND\n";

void print_help(const Registry& registry, const std::string& command) {
  if (!command.empty()) {
    std::optional<std::string> page = polydem::script::manual_page(command);
    if (!page) {
      throw polydem::Error("no manual page for '" + command + "' (polydem -h lists the commands)");
    }
    std::cout << *page;
    return;
  }
  std::cout << polydem::script::banner()
            << ": 2D discrete-element simulation of granular soil made of convex polygons\n\n"
            << kUsage << "\nCommands (polydem -h COMMAND shows its manual page):\n";
  for (const auto& [name, entry] : registry.all()) {
    std::cout << "  " << std::left << std::setw(18) << name << ' ' << entry.summary << '\n';
  }
}

// Within the limits of a deck file (script/deck_text.hpp): `polydem < /dev/zero` stops at once.
std::string read_standard_input() {
  return polydem::script::read_deck_stream(std::cin, "stdin", polydem::script::DeckTextLimits{});
}

int run(const std::vector<std::string>& args, polydem::Log& log,
        polydem::app::Partitions& partitions) {
  CommandLine options = polydem::script::parse_command_line(args);
  Registry registry;
  polydem::script::register_all_commands(registry);
  if (options.help) {
    print_help(registry, options.help_command);
    return 0;
  }
  auto start = std::chrono::steady_clock::now();
  partitions.launch(options);  // the process count first: before any file work
  // Every file the command line writes, none twice; opening them truncates them: none may be
  // the deck about to be read.
  const std::vector<polydem::script::OutputFile> outputs =
      polydem::script::command_line_outputs(options);
  for (const auto& file : outputs)
    if (!options.input.empty() && polydem::same_file(file.path, options.input))  // not stdin
      throw polydem::Error(file.what + " '" + file.path + "' is the input deck (" + options.input +
                           "): opening it would empty the deck; give " + "another file name");
  partitions.start(options, log);  // the screen and log files, one per partition
  log.line(polydem::script::banner());
  partitions.describe(log);

  polydem::Simulation sim(log);
  polydem::script::Interpreter interpreter(registry, sim, log);
  interpreter.set_universe(partitions.universe());
  interpreter.set_echo(options.echo);
  // What the deck must not read or write again; this process's own log the interpreter follows
  // as it is (the `log` command moves it).
  std::vector<polydem::script::OutputFile> others;
  for (const auto& file : outputs)
    if (!log.has_file() || !polydem::same_file(file.path, log.file_path())) others.push_back(file);
  interpreter.set_command_line_outputs(std::move(others));
  for (const auto& [name, values] : options.variables) {
    if (!interpreter.variables().add_index(name, values)) {
      throw polydem::Error("command-line variable '" + name + "' given twice");
    }
  }
  if (options.input.empty()) {
    interpreter.run_text(read_standard_input(), "stdin");
  } else {
    interpreter.run_file(options.input);
  }

  std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  log.line(polydem::script::wall_time_line(elapsed.count()));
  log.flush();
  // The screen output goes to a file with -screen FILE: a full disk must not end in exit 0.
  std::cout.flush();
  if (std::cout.fail())
    throw polydem::Error("cannot write the screen output" +
                         (options.screen_file.empty() ? std::string(" (standard output)")
                                                      : " to '" + options.screen_file + "'") +
                         ": the output is incomplete");
  return interpreter.exit_status();
}

// "ERROR: message" (with -partition "ERROR on partition K: message"); returns the message. A
// log that fails while the error is reported (a full disk) is said too, never a crash.
std::string report_error(polydem::Log& log, const polydem::app::Partitions& partitions,
                         const std::string& message) {
  std::string log_failure;
  try {
    log.flush();  // what was printed before the error comes before it
  } catch (const polydem::Error& error) {
    log_failure = error.what();
  }
  const std::string line = "ERROR" + partitions.where() + ": " + message;
  std::cerr << line << std::endl;
  try {
    log.file_line(line);
    log.flush();
  } catch (const polydem::Error& error) {
    log_failure = error.what();
  }
  if (!log_failure.empty())
    std::cerr << "ERROR" << partitions.where() << ": " << log_failure << std::endl;
  return message;
}

}  // namespace

int main(int argc, char** argv) {
  polydem::Log log;
  polydem::app::Partitions partitions;  // MPI, with -partition, ends with it
  std::string error;
  try {
    return partitions.finish(run(std::vector<std::string>(argv + 1, argv + argc), log, partitions),
                             error);
  } catch (const polydem::Error& failure) {
    error = report_error(log, partitions, failure.what());
  } catch (const std::exception& failure) {
    error = report_error(log, partitions,
                         std::string(failure.what()) + " (internal error: please report it)");
  } catch (...) {
    error = report_error(log, partitions, "unknown internal error (please report it)");
  }
  return partitions.finish(1, error);
}
