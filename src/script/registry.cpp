#include "script/registry.hpp"

#include "util/error.hpp"

namespace polydem::script {

void Registry::add(Command command) {
  if (command.name.empty()) throw Error("a command needs a name");
  if (!command.execute) throw Error("command '" + command.name + "' has nothing to execute");
  std::string name = command.name;
  bool inserted = commands_.emplace(name, std::move(command)).second;
  if (!inserted) throw Error("command '" + name + "' is registered twice");
}

const Command* Registry::find(const std::string& name) const {
  auto found = commands_.find(name);
  return found == commands_.end() ? nullptr : &found->second;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> names;
  names.reserve(commands_.size());
  for (const auto& entry : commands_) names.push_back(entry.first);
  return names;
}

}  // namespace polydem::script
