#pragma once
// File-system helpers shared by the writers.
#include <string>

namespace polydem {

// Creates the folder that will hold `path` (and its parents) if missing; throws polydem::Error.
void ensure_parent_directory(const std::string& path);

// True when the two paths name the same file: the same existing file (also through links or
// different spellings, `./d.in` and `d.in`), or the same path once made absolute and normal.
bool same_file(const std::string& a, const std::string& b);

// A key of the file `path` names, the same for two paths exactly when same_file says they are
// one file: the device and inode of an existing file, else the absolute, normal path. For
// finding one file among many (the command line's outputs) in a map, without comparing every
// pair.
std::string file_identity(const std::string& path);

// True when `path` is `before` + one or more digits + `after` (a dump's FILE_0000000100.vtp, a
// checkpoint's ck_100.h5), the folder compared as by same_file. `after` holds no folder.
bool is_numbered_file(const std::string& path, const std::string& before, const std::string& after);

}  // namespace polydem
