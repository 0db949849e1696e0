// thermo_style custom KEYWORD ...   (KEYWORD: a thermo keyword or v_NAME)
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

// v_NAME columns: the deck's equal-style variables, evaluated when a row is written.
class DeckVariables : public ThermoVariables {
public:
  explicit DeckVariables(Interpreter& interpreter) : interpreter_(interpreter) {}
  void check(const std::string& name) const override {
    const Variable* variable = interpreter_.variables().find(name);
    if (variable == nullptr)
      throw Error("thermo keyword 'v_" + name + "': no variable '" + name + "'");
    if (variable->style != VariableStyle::equal)
      throw Error("thermo keyword 'v_" + name + "': variable '" + name + "' is " +
                  style_name(variable->style) + "-style, not equal-style");
  }
  double value(const std::string& name) override {
    check(name);
    return interpreter_.evaluate("v_" + name);
  }

private:
  Interpreter& interpreter_;
};

void thermo_style_command(Context& ctx, const Args& args) {
  require_args(args, 2, "thermo_style custom KEYWORD ...");
  if (args[0] != "custom")
    throw Error("thermo style '" + args[0] + "' is unknown (available: custom)");
  ThermoWriter& thermo = thermo_writer(ctx.sim);
  thermo.set_keywords(Args(args.begin() + 1, args.end()));
  thermo.set_variables(std::make_unique<DeckVariables>(ctx.interpreter));
  if (thermo.table_keeps_other_columns())
    ctx.interpreter.warning("the thermo table " + thermo.table()->path() +
                            " keeps its columns; the new ones go to the screen and the log (give "
                            "`thermo_modify table FILE` for a table with them)");
}

}  // namespace

void register_command_thermo_style(Registry& registry) {
  registry.add({"thermo_style", "choose the thermo keywords (thermo keywords, v_NAME)",
                thermo_style_command});
}

}  // namespace polydem::script
