// polydem: runs a deck. The work is all in the library; main() turns the command line into an
// interpreter run, and any error into one line "ERROR: <message>" on stderr (and in the log)
// with exit status 1 -- never a stack trace or an abort.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/files.hpp"
#include "script/command_line.hpp"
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
    "               [-echo none|screen|log|both] [-screen none] [-h [COMMAND]]\n"
    "  -in DECK      the deck to run (default: read it from standard input)\n"
    "  -var NAME V.. define an index variable before the deck runs (repeatable); the deck's\n"
    "                own `variable NAME index ...` then keeps this value\n"
    "  -log FILE     the log file (default log.polydem); none: no log file\n"
    "  -echo WHERE   where each command is echoed: none, screen, log (default) or both\n"
    "  -screen none  nothing on the screen (errors still go to stderr)\n"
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

std::string read_standard_input() {
  std::ostringstream text;
  text << std::cin.rdbuf();
  return text.str();
}

int run(const std::vector<std::string>& args, polydem::Log& log) {
  CommandLine options = polydem::script::parse_command_line(args);
  Registry registry;
  polydem::script::register_all_commands(registry);
  if (options.help) {
    print_help(registry, options.help_command);
    return 0;
  }
  auto start = std::chrono::steady_clock::now();
  log.set_screen(options.screen);
  // Opening the log truncates it: it must not be the deck about to be read.
  if (!options.input.empty() && options.log_file != "none" &&
      polydem::same_file(options.log_file, options.input))
    throw polydem::Error("the log file '" + options.log_file + "' is the input deck (" +
                         options.input + "): give another -log FILE");
  log.open_file(options.log_file);  // "none" opens nothing
  log.line(polydem::script::banner());

  polydem::Simulation sim(log);
  polydem::script::Interpreter interpreter(registry, sim, log);
  interpreter.set_echo(options.echo);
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
  return interpreter.exit_status();
}

void report_error(polydem::Log& log, const std::string& message) {
  std::string log_failure;
  try {
    log.flush();  // what was printed before the error comes before it
  } catch (const polydem::Error& error) {
    log_failure = error.what();
  }
  std::cerr << "ERROR: " << message << std::endl;
  try {
    log.file_line("ERROR: " + message);
    log.flush();
  } catch (const polydem::Error& error) {
    log_failure = error.what();
  }
  // A log that fails while the error is reported (a full disk) is said too, never a crash.
  if (!log_failure.empty()) std::cerr << "ERROR: " << log_failure << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  polydem::Log log;
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc), log);
  } catch (const polydem::Error& error) {
    report_error(log, error.what());
  } catch (const std::exception& error) {
    report_error(log, std::string(error.what()) + " (internal error: please report it)");
  } catch (...) {
    report_error(log, "unknown internal error (please report it)");
  }
  return 1;
}
