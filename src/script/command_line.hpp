#pragma once
// The command line of the polydem executable, LAMMPS style:
//   polydem [-in DECK] [-var NAME VALUE ...]... [-log FILE|none] [-echo none|screen|log|both]
//           [-screen FILE|none] [-partition MxN ...] [-plog FILE|none] [-pscreen FILE|none]
//           [-h [COMMAND]]
// Short forms as in LAMMPS: -i -v -l -e -sc -p -pl -ps, and -help for -h. Without -in the deck is
// read from standard input (to its end, before it runs). The values of -var run up to the next
// flag, so a negative number is a value: `-var x -1`.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "script/interpreter.hpp"
#include "script/output_files.hpp"

namespace polydem::script {

struct CommandLine {
  std::string input;                                                        // empty: standard input
  std::vector<std::pair<std::string, std::vector<std::string>>> variables;  // in order given
  std::string log_file = "log.polydem";                                     // "none": no log file
  bool log_given = false;  // -log was given (else log_file is the default)
  Echo echo = Echo::log;   // commands are echoed to the log file only
  bool screen = true;
  std::string screen_file;  // -screen FILE: the screen output goes to FILE
  // -partition: the processes of each partition (all 1); empty without -partition. -plog and
  // -pscreen: the partitions' log and screen files FILE.K, or none; empty: from -log, -screen.
  std::vector<int> partitions;
  std::string partition_log;
  std::string partition_screen;
  bool help = false;
  std::string help_command;  // -h NAME: that command's manual page
};

// Throws polydem::Error for an unknown flag, a missing value or a bad value.
CommandLine parse_command_line(const std::vector<std::string>& args);

// The log and the screen file of partition K with -partition, as LAMMPS names them: FILE.K from
// -plog / -pscreen FILE, else from -log / -screen FILE, else log.polydem.K and screen.K; "none"
// when the flag that decides is none (for the screen also -screen none).
std::string partition_log_file(const CommandLine& line, int partition);
std::string partition_screen_file(const CommandLine& line, int partition);

// Every file the command line makes polydem write: the log and the screen file, and with
// -partition those of the universe and of every partition, and the handout of sweep values,
// each with the flag that names it (OutputFile::origin). Throws polydem::Error, before anything
// is opened, when two of them are one file (`-log F -screen F`, `-plog X -pscreen X`, `-log lg.0
// -plog lg`): the message names both and their flags. Linear in the number of files (one
// file-system look-up each), so a large partition count costs little.
std::vector<OutputFile> command_line_outputs(const CommandLine& line);

// "polydem (version 0.1.0)".
std::string banner();

// "Total wall time: h:mm:ss", seconds rounded down.
std::string wall_time_line(double seconds);

}  // namespace polydem::script
