// log FILE [append] | log none
#include "util/log.hpp"

#include "io/files.hpp"
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "log FILE [append] | log none";

void execute_log(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "none") {
    require_at_most_args(args, 1, kUsage);
    context.log.close_file();
    return;
  }
  Keywords keywords(args, 1, {{"append", 0}});
  context.interpreter.require_file_access("log");
  refuse_deck_overwrite(context.interpreter, args[0], "the log file");
  const ThermoWriter* thermo =
      dynamic_cast<const ThermoWriter*>(context.sim.find_writer(ThermoWriter::kId));
  if (thermo && thermo->table() && same_file(args[0], thermo->table()->path()))
    throw Error("the log file '" + args[0] + "' is the thermo table: choose another file name");
  context.log.open_file(args[0], keywords.has("append"));
}

}  // namespace

void register_command_log(Registry& registry) {
  registry.add(
      {"log", "write the log to another file (or append to it), or close it", execute_log});
}

}  // namespace polydem::script
