#include "script/command_line.hpp"

#include <cstdio>
#include <map>
#include <set>

#include "io/files.hpp"
#include "script/universe.hpp"
#include "util/error.hpp"
#include "util/special_files.hpp"

#ifndef POLYDEM_VERSION
#define POLYDEM_VERSION "unknown"
#endif

namespace polydem::script {

namespace {

// The canonical name of a flag (short forms included), or "" for a word that is not a flag.
std::string flag_name(const std::string& word) {
  if (word == "-in" || word == "-i") return "-in";
  if (word == "-var" || word == "-v") return "-var";
  if (word == "-log" || word == "-l") return "-log";
  if (word == "-echo" || word == "-e") return "-echo";
  if (word == "-screen" || word == "-sc") return "-screen";
  if (word == "-h" || word == "-help" || word == "--help") return "-h";
  if (word == "-partition" || word == "-p") return "-partition";
  if (word == "-plog" || word == "-pl") return "-plog";
  if (word == "-pscreen" || word == "-ps") return "-pscreen";
  return "";
}

class FlagReader {
public:
  explicit FlagReader(const std::vector<std::string>& args) : args_(args) {}
  bool done() const { return pos_ >= args_.size(); }
  const std::string& take() { return args_[pos_++]; }
  bool next_is_value() const { return !done() && flag_name(args_[pos_]).empty(); }
  const std::string& value(const std::string& flag) {
    if (!next_is_value()) throw Error("command-line flag " + flag + " needs a value");
    return take();
  }

private:
  const std::vector<std::string>& args_;
  std::size_t pos_ = 0;
};

void read_variable(FlagReader& reader, CommandLine& line) {
  std::string name = reader.value("-var");
  std::vector<std::string> values;
  while (reader.next_is_value()) values.push_back(reader.take());
  if (values.empty()) throw Error("command-line flag -var " + name + " needs at least one value");
  line.variables.emplace_back(name, values);
}

// -partition MxN ... (one process per partition: polydem is not domain-decomposed), -plog and
// -pscreen. Returns false for another flag.
bool read_partition_flag(const std::string& flag, FlagReader& reader, CommandLine& line) {
  if (flag == "-plog" || flag == "-pscreen") {
    (flag == "-plog" ? line.partition_log : line.partition_screen) = reader.value(flag);
    return true;
  }
  if (flag != "-partition") return false;
  std::vector<std::string> words;
  while (reader.next_is_value()) words.push_back(reader.take());
  line.partitions = parse_partition_sizes(words);
  for (int processes : line.partitions) {
    if (processes != 1) {
      throw Error("-partition: a partition of " + std::to_string(processes) +
                  " processes cannot run: polydem is not domain-decomposed, so each partition is"
                  " one process (with OMP_NUM_THREADS threads); use -partition Mx1");
    }
  }
  return true;
}

// The rules of LAMMPS for partitions: the deck from a file, -plog and -pscreen only with them.
void check_partition_flags(const CommandLine& line) {
  if (line.partitions.empty()) {
    if (!line.partition_log.empty()) throw Error("-plog needs -partition");
    if (!line.partition_screen.empty()) throw Error("-pscreen needs -partition");
  } else if (line.input.empty() && !line.help) {
    throw Error("-partition needs -in DECK: the partitions cannot all read standard input");
  }
}

void read_flag(const std::string& flag, FlagReader& reader, CommandLine& line) {
  if (read_partition_flag(flag, reader, line)) return;
  if (flag == "-in") {
    line.input = reader.value(flag);
  } else if (flag == "-var") {
    read_variable(reader, line);
  } else if (flag == "-log") {
    line.log_file = reader.value(flag);
    line.log_given = true;
  } else if (flag == "-echo") {
    const std::string& word = reader.value(flag);
    std::optional<Echo> echo = echo_from_word(word);
    if (!echo) throw Error("-echo expects none, screen, log or both, got '" + word + "'");
    line.echo = *echo;
  } else if (flag == "-screen") {
    const std::string& word = reader.value(flag);
    if (word == "none") {
      line.screen = false;
    } else {
      line.screen_file = word;
    }
  } else {  // -h
    line.help = true;
    if (reader.next_is_value()) line.help_command = reader.take();
  }
}

}  // namespace

CommandLine parse_command_line(const std::vector<std::string>& args) {
  CommandLine line;
  FlagReader reader(args);
  std::set<std::string> seen;  // every flag but -var (one per variable) once
  while (!reader.done()) {
    const std::string& word = reader.take();
    std::string flag = flag_name(word);
    if (flag.empty()) {
      throw Error("unknown command-line argument '" + word + "' (polydem -h lists the flags)");
    }
    if (flag != "-var" && !seen.insert(flag).second)
      throw Error(flag + " given twice (as '" + word + "'): give it once");
    read_flag(flag, reader, line);
  }
  check_partition_flags(line);
  return line;
}

namespace {

// FILE.K from the first of `partition_flag` (-plog, -pscreen) and `flag` (-log, -screen) that is
// given, else `fallback`.K; "none" when the one that decides is none. `origin` says which.
std::string partition_file(const std::string& partition_flag, const char* partition_flag_name,
                           const std::string& flag, const char* flag_name,
                           const std::string& fallback, int partition, std::string* origin) {
  std::string base = fallback;
  std::string from = "the default " + fallback + ".K";
  if (!partition_flag.empty()) {
    base = partition_flag;
    from = std::string(partition_flag_name) + " " + partition_flag;
  } else if (!flag.empty()) {
    base = flag;
    from = std::string(flag_name) + " " + flag;
  }
  if (origin) *origin = from;
  return base == "none" ? base : base + "." + std::to_string(partition);
}

std::string screen_flag(const CommandLine& line) {
  return line.screen ? line.screen_file : std::string("none");
}

std::string log_flag(const CommandLine& line) { return line.log_given ? line.log_file : ""; }

// `file` (its what and path) with its origin, for messages: "the universe log 'lg.0' (-log lg.0)".
std::string described(const OutputFile& file) {
  return file.what + " '" + file.path + "' (" + file.origin + ")";
}

}  // namespace

std::string partition_log_file(const CommandLine& line, int partition) {
  return partition_file(line.partition_log, "-plog", log_flag(line), "-log", "log.polydem",
                        partition, nullptr);
}

std::string partition_screen_file(const CommandLine& line, int partition) {
  return partition_file(line.partition_screen, "-pscreen", screen_flag(line), "-screen", "screen",
                        partition, nullptr);
}

std::vector<OutputFile> command_line_outputs(const CommandLine& line) {
  std::vector<OutputFile> files;
  const std::string log_origin =
      line.log_given ? "-log " + line.log_file : std::string("the default log.polydem");
  const std::string screen_origin = "-screen " + line.screen_file;
  if (line.partitions.empty()) {
    if (line.log_file != "none") files.push_back({"the log file", line.log_file, log_origin});
    if (!line.screen_file.empty())
      files.push_back({"the screen file", line.screen_file, screen_origin});
  } else {
    if (line.log_file != "none") files.push_back({"the universe log", line.log_file, log_origin});
    if (line.screen && !line.screen_file.empty())
      files.push_back({"the universe screen file", line.screen_file, screen_origin});
    for (int k = 0; k < static_cast<int>(line.partitions.size()); ++k) {
      const std::string part = " of partition " + std::to_string(k);
      std::string origin;
      const std::string screen = partition_file(line.partition_screen, "-pscreen",
                                                screen_flag(line), "-screen", "screen", k, &origin);
      if (screen != "none") files.push_back({"the screen file" + part, screen, origin});
      const std::string log = partition_file(line.partition_log, "-plog", log_flag(line), "-log",
                                             "log.polydem", k, &origin);
      if (log != "none") files.push_back({"the log file" + part, log, origin});
    }
    files.push_back(
        {"the partitions' handout of sweep values", kHandoutFile, std::string("its fixed name")});
  }
  // One file-system look-up per file, then a map: two outputs that are one file.
  std::map<std::string, std::size_t> seen;
  for (std::size_t k = 0; k < files.size(); ++k) {
    refuse_blocking_output(files[k].path, files[k].what + " (" + files[k].origin + ")");
    if (is_character_device(files[k].path)) continue;  // -log /dev/null -screen /dev/null
    const auto [at, fresh] = seen.emplace(file_identity(files[k].path), k);
    if (!fresh)
      throw Error(described(files[at->second]) + " and " + described(files[k]) +
                  " are one file: polydem would write both into it; give them different names");
  }
  return files;
}

std::string banner() { return std::string("polydem (version ") + POLYDEM_VERSION + ")"; }

std::string wall_time_line(double seconds) {
  long total = seconds > 0 ? static_cast<long>(seconds) : 0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "Total wall time: %ld:%02ld:%02ld", total / 3600,
                total / 60 % 60, total % 60);
  return buffer;
}

}  // namespace polydem::script
