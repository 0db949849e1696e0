// thermo_modify KEYWORD VALUE ...: table FILE|none, flush yes|no, format WHAT FORMAT | format none
#include "io/files.hpp"
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/numbers.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/suggest.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "thermo_modify [table FILE|none [append yes|no]] [flush yes|no] "
    "[format line|int|float|M|KEYWORD FORMAT] [format none]";

// `append`: continue the table in FILE (yes, no, or "" for the default: yes after read_restart,
// when FILE is a table that can be continued; else a new table, with a warning saying why).
void set_table(Context& ctx, ThermoWriter& thermo, const std::string& path,
               const std::string& append) {
  if (path != "none") {
    refuse_deck_overwrite(ctx.interpreter, path, "the thermo table");
    if (ctx.log.has_file() && same_file(path, ctx.log.file_path()))
      throw Error("the thermo table '" + path + "' is the log file: choose another file name");
  }
  if (path == "none") {
    if (!append.empty()) throw Error("append needs a table FILE, not none");
    thermo.set_table(path);
    return;
  }
  if (append.empty() ? !ctx.interpreter.state_from_restart() : !parse_yes_no(append, "append")) {
    thermo.set_table(path);
    return;
  }
  if (!append.empty()) {
    thermo.continue_table(path, ctx.sim);
    return;
  }
  try {
    thermo.continue_table(path, ctx.sim);
  } catch (const Error& error) {
    ctx.interpreter.warning(std::string(error.what()) + ": a new table is started");
    thermo.set_table(path);
  }
}

// format line "F1 F2 ..." | int F | float F | M F (column M, from 1) | KEYWORD F | none
std::size_t set_format(ThermoWriter& thermo, const Args& args, std::size_t pos) {
  ThermoFormats& formats = thermo.formats();
  if (pos >= args.size()) throw Error("keyword 'format' needs a value: " + std::string(kUsage));
  const std::string& what = args[pos];
  if (what == "none") {
    formats.reset();
    return pos + 1;
  }
  if (pos + 1 >= args.size()) throw Error("format " + what + " needs a format string");
  const std::string& format = args[pos + 1];
  if (what == "line") {
    formats.set_line(format);
  } else if (what == "int") {
    formats.set_int(format);
  } else if (what == "float") {
    formats.set_float(format);
  } else if (const std::optional<long> column = read_integer(what)) {
    if (*column < 1 || *column > static_cast<long>(thermo.keywords().size()))
      throw Error("format column " + what + ": thermo_style has " +
                  std::to_string(thermo.keywords().size()) + " columns");
    formats.set_column(static_cast<int>(*column), format);
  } else {
    const std::vector<std::string>& keywords = thermo.keywords();
    if (std::find(keywords.begin(), keywords.end(), what) == keywords.end())
      throw Error("format '" + what + "': not line, int, float, none, a column number or a " +
                  "keyword of thermo_style" + available_words(what, keywords));
    formats.set_keyword(what, format);
  }
  return pos + 2;
}

void thermo_modify_command(Context& ctx, const Args& args) {
  require_args(args, 2, kUsage);
  ThermoWriter& thermo = thermo_writer(ctx.sim);
  bool table_given = false, flush_given = false, append_given = false;
  std::string table, append;
  for (std::size_t pos = 0; pos < args.size();) {
    const std::string& keyword = args[pos];
    if (keyword == "format") {
      pos = set_format(thermo, args, pos + 1);
      continue;
    }
    if (keyword != "table" && keyword != "flush" && keyword != "append")
      throw Error("unknown keyword '" + keyword + "'" +
                  available_words(keyword, {"table", "append", "flush", "format"}));
    bool& given = keyword == "table"   ? table_given
                  : keyword == "flush" ? flush_given
                                       : append_given;
    if (given) throw Error("keyword '" + keyword + "' given twice");
    given = true;
    if (pos + 1 >= args.size()) throw Error("keyword '" + keyword + "' needs 1 value");
    const std::string& value = args[pos + 1];
    if (keyword == "table")
      table = value;
    else if (keyword == "append")
      append = value;
    else
      thermo.set_flush(parse_yes_no(value, "flush"));
    pos += 2;
  }
  if (append_given && !table_given) throw Error("append needs table FILE in the same command");
  if (table_given) set_table(ctx, thermo, table, append);
}

}  // namespace

void register_command_thermo_modify(Registry& registry) {
  registry.add({"thermo_modify", "thermo output options: table file, flushing, number formats",
                thermo_modify_command});
}

}  // namespace polydem::script
