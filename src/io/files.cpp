#include "io/files.hpp"

#include <filesystem>
#include <system_error>

#include "util/error.hpp"

namespace polydem {

void ensure_parent_directory(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw Error("cannot create folder '" + parent.string() + "': " + ec.message());
}

}  // namespace polydem
