// libFuzzer target for the deck interpreter: any bytes, run as a deck and evaluated as an
// expression, must end in a polydem::Error at worst. A crash, a sanitizer report, any other
// exception (it escapes and aborts) or a hang is a bug.
//
// The interpreter is made finite and harmless for arbitrary input by its options: no file
// access (include, jump FILE, log FILE and print file are errors), a limit on executed commands
// (an endless label/jump loop is a valid deck, not a hang), on line length and on variable
// references per evaluation. Only the language commands are registered: a simulation command
// such as `run 100000000` would be a legitimate long run, not a bug of the interpreter.
//
// Build and run: scripts/fuzz.sh [seconds]   (clang, -DPOLYDEM_FUZZ=ON, build dir build-fuzz)
#include <cstddef>
#include <cstdint>
#include <string>

#include "script/interpreter.hpp"
#include "script/language_commands.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace {

polydem::script::InterpreterOptions fuzz_options() {
  polydem::script::InterpreterOptions options;
  options.allow_file_access = false;
  // Small limits: they keep each input fast (a string growing in a loop is quadratic in the
  // line length) while still far beyond what the fuzzer's short inputs need to reach any code.
  options.max_commands = 1000;
  options.max_line_length = 16 * 1024;
  options.max_references = 10000;
  return options;
}

// A fresh engine per input, so that no input depends on an earlier one (reproducible crashes).
polydem::script::Registry language_registry() {
  polydem::script::Registry registry;
  polydem::script::register_language_commands(registry);
  return registry;
}

class Engine {
public:
  Engine() : sim_(log_), interpreter_(registry_, sim_, log_, fuzz_options()) {
    log_.set_screen(false);
    interpreter_.set_echo(polydem::script::Echo::none);
    // Something for v_NAME and ${NAME} to find, of every style.
    interpreter_.variables().set_equal("a", "2.5");
    interpreter_.variables().set_string("s", "polydem");
    interpreter_.variables().add_index("p", {"200e3", "400e3"});
    interpreter_.variables().add_loop("i", 1, 3);
  }
  polydem::script::Interpreter& interpreter() { return interpreter_; }

private:
  polydem::script::Registry registry_ = language_registry();
  polydem::Log log_;
  polydem::Simulation sim_;
  polydem::script::Interpreter interpreter_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  {
    Engine engine;
    try {
      engine.interpreter().run_text(text, "fuzz.in");
    } catch (const polydem::Error&) {
      // A clean error is the expected outcome of most inputs.
    }
  }
  {
    Engine engine;
    try {
      engine.interpreter().evaluate(text);
    } catch (const polydem::Error&) {
    }
  }
  return 0;
}
