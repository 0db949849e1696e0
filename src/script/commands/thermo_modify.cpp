// thermo_modify table FILE|none: also write the thermo rows to a plain table file.
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_thermo_modify(Registry& registry) {
  registry.add({"thermo_modify", "change thermo output options (table file)",
                [](Context& ctx, const Args& args) {
                  require_args(args, 2, "thermo_modify table FILE|none");
                  const Keywords kw(args, 0, {{"table", 1}});
                  thermo_writer(ctx.sim).set_table(kw.word("table", "none"));
                }});
}

}  // namespace polydem::script
