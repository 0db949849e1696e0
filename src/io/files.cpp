#include "io/files.hpp"

#include <sys/stat.h>

#include <cctype>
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

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  // weakly_canonical resolves the part of a path that exists and keeps the rest as spelt: a
  // relative path none of whose folders exist yet would stay relative ("out/x" against
  // "/here/out/x" for "./out//x"). So both are made absolute first, and normalised after.
  const auto resolved = [&ec](const std::string& path) {
    const fs::path absolute = fs::absolute(path, ec);
    return ec ? fs::path() : fs::weakly_canonical(absolute, ec).lexically_normal();
  };
  const fs::path pa = resolved(a);
  if (ec) return false;
  const fs::path pb = resolved(b);
  return !ec && pa == pb;
}

std::string file_identity(const std::string& path) {
  namespace fs = std::filesystem;
  struct stat status;
  if (::stat(path.c_str(), &status) == 0)
    return "inode " + std::to_string(status.st_dev) + ":" + std::to_string(status.st_ino);
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return "path " + path;
  const fs::path normal = fs::weakly_canonical(absolute, ec).lexically_normal();
  return "path " + (ec ? absolute.lexically_normal() : normal).string();
}

bool is_numbered_file(const std::string& path, const std::string& before,
                      const std::string& after) {
  namespace fs = std::filesystem;
  // `before` = FOLDER/PREFIX (PREFIX may be empty): split it as if a digit followed.
  const fs::path pattern = fs::path(before + "0");
  std::string prefix = pattern.filename().string();
  prefix.pop_back();
  const std::string name = fs::path(path).filename().string();
  if (name.size() <= prefix.size() + after.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - after.size(), after.size(), after) != 0)
    return false;
  for (std::size_t k = prefix.size(); k < name.size() - after.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(name[k]))) return false;
  const std::string folder = fs::path(path).parent_path().string();
  const std::string own_folder = pattern.parent_path().string();
  return same_file(folder.empty() ? "." : folder, own_folder.empty() ? "." : own_folder);
}

}  // namespace polydem
