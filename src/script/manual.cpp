#include "script/manual.hpp"

namespace polydem::script {

std::optional<std::string> manual_page(const std::string& command) {
  for (std::size_t index = 0; index < kManualPageCount; ++index) {
    if (command == kManualPages[index].name) return std::string(kManualPages[index].text);
  }
  return std::nullopt;
}

std::vector<std::string> manual_page_names() {
  std::vector<std::string> names;
  for (std::size_t index = 0; index < kManualPageCount; ++index) {
    names.emplace_back(kManualPages[index].name);
  }
  return names;
}

}  // namespace polydem::script
