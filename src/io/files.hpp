#pragma once
// File-system helpers shared by the writers.
#include <string>

namespace polydem {

// Creates the folder that will hold `path` (and its parents) if missing; throws polydem::Error.
void ensure_parent_directory(const std::string& path);

}  // namespace polydem
