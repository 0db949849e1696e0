#pragma once
// The commands of the deck language itself (variable, print, include, label, jump, next, if,
// log, echo, clear, quit), for callers that want the language without the simulation commands:
// the fuzzer, whose decks must not start long runs, and interpreter unit tests.
#include "script/registry.hpp"

namespace polydem::script {

void register_language_commands(Registry& registry);

}  // namespace polydem::script
