// libFuzzer target, run mode: any bytes, run as a deck with every command of polydem, must end
// in a polydem::Error at worst. Unlike fuzz_deck.cpp (the language alone), the decks here
// make shapes, materials, walls and samples and run them, so that the neighbour grid, the
// value checks, the motion guards, the stages and the restart and dump writers are fuzzed
// too. A crash, a sanitizer report, another exception, a hang or a memory blow-up is a bug.
//
// Made finite and harmless whatever the input, by the harness only (the engine is unchanged):
// - tiny samples: at most kMaxParticles particles (create_particles refuses more);
// - a budget of kMaxSteps time steps per input over all runs (a writer that stops the run,
//   put back by `clear`), a step with pore water counting 1 + pores / kPoresPerStep (the
//   network's step and remesh cost grows with its pores, and the engine allows a mesh of many
//   more pores than grains in a loosely filled box), and the interpreter's limits on commands,
//   lines and references;
// - no file access for the language (include, jump FILE, log FILE, print file), and file names
//   without '/' for dump, restart and thermo table files, written in a scratch directory that
//   is emptied after each input;
// - one thread. libFuzzer's -timeout and -rss_limit_mb cap time and memory (scripts/fuzz.sh).
//
// Build and run: scripts/fuzz.sh run [seconds]   (clang, -DPOLYDEM_FUZZ=ON, build-fuzz/)
#include <omp.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "script/interpreter.hpp"
#include "script/registry.hpp"
#include "sim/component.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace {

using polydem::Error;
using polydem::script::Args;
using polydem::script::Command;
using polydem::script::Context;
using polydem::script::Registry;

constexpr std::size_t kMaxParticles = 48;
constexpr double kMaxSteps = 3000;
constexpr double kPoresPerStep = 32;

// Stops the run once the input has spent its steps. Its id holds a NUL, which no deck word can
// (the reader refuses NUL bytes), so `undump` cannot remove it.
class StepBudget : public polydem::Writer {
public:
  explicit StepBudget(double& spent) : Writer(std::string("fuzz\0budget", 11)), spent_(spent) {}
  void after_step(const polydem::Simulation& sim, bool) override {
    spent_ += 1.0;
    if (const auto* water = sim.find_force<polydem::PorePressure>())
      spent_ += static_cast<double>(water->pore_count()) / kPoresPerStep;
    if (spent_ > kMaxSteps) throw Error("fuzz: the step budget of this input is spent");
  }

private:
  double& spent_;
};

double steps_spent = 0;

void add_budget(polydem::Simulation& sim) {
  sim.add_writer(std::make_unique<StepBudget>(steps_spent));
}

// The commands that name files: their file names stay in the scratch directory.
bool names_files(const std::string& command) {
  return command == "dump" || command == "write_dump" || command == "write_restart" ||
         command == "read_restart" || command == "restart" || command == "thermo_modify";
}

// Every command of polydem, some behind a guard of the harness.
Registry fuzz_registry() {
  Registry all;
  polydem::script::register_all_commands(all);
  Registry guarded;
  for (const auto& [name, command] : all.all()) {
    Command c = command;
    const auto inner = command.execute;
    if (names_files(name)) {
      c.execute = [inner](Context& ctx, const Args& args) {
        for (const std::string& word : args)
          if (word.find('/') != std::string::npos || word.empty())
            throw Error("fuzz: file names stay in the scratch directory");
        inner(ctx, args);
      };
    } else if (name == "create_particles") {
      c.execute = [inner](Context& ctx, const Args& args) {
        const std::size_t n = ctx.sim.particles().size();
        if (n >= kMaxParticles) throw Error("fuzz: tiny samples only");
        if (args.size() > 1 && args[0] == "random") {
          const long wanted = std::strtol(args[1].c_str(), nullptr, 10);
          if (wanted > static_cast<long>(kMaxParticles - n)) throw Error("fuzz: tiny samples only");
        }
        inner(ctx, args);
      };
    } else if (name == "clear") {
      c.execute = [inner](Context& ctx, const Args& args) {
        inner(ctx, args);
        add_budget(ctx.sim);
      };
    }
    guarded.add(std::move(c));
  }
  return guarded;
}

polydem::script::InterpreterOptions fuzz_options() {
  polydem::script::InterpreterOptions options;
  options.allow_file_access = false;
  options.max_commands = 500;
  options.max_line_length = 16 * 1024;
  options.max_references = 10000;
  return options;
}

std::filesystem::path scratch;

void empty_scratch() {
  std::error_code ignored;
  for (const auto& entry : std::filesystem::directory_iterator(scratch, ignored))
    std::filesystem::remove_all(entry.path(), ignored);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char pattern[] = "/tmp/polydem_fuzz_run_XXXXXX";
  if (::mkdtemp(pattern) == nullptr || ::chdir(pattern) != 0) std::abort();
  scratch = pattern;
  std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(scratch, ignored);
  });
  omp_set_num_threads(1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Registry registry = fuzz_registry();
  const std::string text(reinterpret_cast<const char*>(data), size);
  steps_spent = 0;
  {
    polydem::Log log;
    log.set_screen(false);
    polydem::Simulation sim(log);
    sim.set_progress_interval(1e30);
    add_budget(sim);
    polydem::script::Interpreter interpreter(registry, sim, log, fuzz_options());
    interpreter.set_echo(polydem::script::Echo::none);
    try {
      interpreter.run_text(text, "fuzz.in");
    } catch (const Error&) {
      // A clean error is the expected outcome of most inputs.
    }
  }
  empty_scratch();
  return 0;
}
