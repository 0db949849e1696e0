#include "script/language_commands.hpp"

namespace polydem::script {

// Defined in script/commands/NAME.cpp.
void register_command_variable(Registry&);
void register_command_print(Registry&);
void register_command_include(Registry&);
void register_command_label(Registry&);
void register_command_jump(Registry&);
void register_command_next(Registry&);
void register_command_if(Registry&);
void register_command_log(Registry&);
void register_command_echo(Registry&);
void register_command_clear(Registry&);
void register_command_quit(Registry&);

void register_language_commands(Registry& registry) {
  register_command_variable(registry);
  register_command_print(registry);
  register_command_include(registry);
  register_command_label(registry);
  register_command_jump(registry);
  register_command_next(registry);
  register_command_if(registry);
  register_command_log(registry);
  register_command_echo(registry);
  register_command_clear(registry);
  register_command_quit(registry);
}

}  // namespace polydem::script
