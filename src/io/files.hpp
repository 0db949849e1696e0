#pragma once
// File-system helpers shared by the writers.
#include <string>

namespace polydem {

// Creates the folder that will hold `path` (and its parents) if missing; throws polydem::Error.
void ensure_parent_directory(const std::string& path);

// True when the two paths name the same file: the same existing file (also through links or
// different spellings, `./d.in` and `d.in`), or the same path once made absolute and normal.
bool same_file(const std::string& a, const std::string& b);

// True when `path` is `before` + one or more digits + `after` (a dump's FILE_0000000100.vtp, a
// checkpoint's ck_100.h5), the folder compared as by same_file. `after` holds no folder.
bool is_numbered_file(const std::string& path, const std::string& before, const std::string& after);

}  // namespace polydem
