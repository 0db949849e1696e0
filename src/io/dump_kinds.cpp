#include <utility>

#include "io/dump_kind.hpp"
#include "util/error.hpp"
#include "util/suggest.hpp"

namespace polydem {

namespace {

// The table of kinds: name -> factory. A new kind adds one line here.
const std::vector<std::pair<const char*, DumpKindFactory>>& kinds() {
  static const std::vector<std::pair<const char*, DumpKindFactory>> table = {
      {"particles", make_particles_dump},
      {"contacts", make_contacts_dump},
      {"walls", make_walls_dump},
      {"pores", make_pores_dump},
  };
  return table;
}

}  // namespace

std::vector<std::string> dump_kind_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : kinds()) names.emplace_back(name);
  return names;
}

std::unique_ptr<DumpKind> make_dump_kind(const std::string& name) {
  for (const auto& [kind, factory] : kinds())
    if (name == kind) return factory();
  throw Error("unknown dump kind '" + name + "'" + available_words(name, dump_kind_names()));
}

}  // namespace polydem
