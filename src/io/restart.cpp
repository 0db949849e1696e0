#include "io/restart.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/files.hpp"
#include "io/hdf5_image.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

constexpr std::size_t kImageIncrement = std::size_t{1} << 20;  // growth of the image in memory

// HDF5 shuts itself down at exit (an atexit H5close). After a read that met a damaged object
// header, the shutdown cannot close that file and prints "HDF5: infinite loop closing library"
// and a line of interface codes below polydem's own error. Every file polydem writes is complete
// (and on disk) before its command returns, so nothing is lost by skipping the shutdown; it
// must be asked for before the library's first use, hence at static initialisation.
const bool kNoShutdownAtExit = H5dont_atexit() >= 0;

// An open HDF5 file, closed on scope exit. H5F_CLOSE_STRONG closes every object still open in
// the file with it. Three ways to open one: a file on disk, to read it; a new file made in memory
// (hdf5_image.hpp) and written to disk once complete, by write_restart; and that finished image,
// read back in memory before it is written.
class Hdf5File {
public:
  enum class Open { read_disk, create_image, read_image };

  // `image` is null for read_disk.
  Hdf5File(const std::string& path, Open open, hdf5::MemoryImage* image) {
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    // Format of HDF5 1.10 and later: all metadata (superblock, object headers and the chunk
    // indices) carry checksums, so a damaged file is detected instead of being read as garbage.
    // (The 1.8 format indexes chunks with version-1 B-trees, which have none: one damaged byte
    // in such a tree made a dataset read back as its fill value, a friction of 0, unnoticed.)
    H5Pset_libver_bounds(access, H5F_LIBVER_V110, H5F_LIBVER_LATEST);
    H5Pset_fclose_degree(access, H5F_CLOSE_STRONG);
    if (open == Open::read_disk) {
      id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access);
    } else if (open == Open::read_image) {
      // The core driver on a copy of the image (H5Pset_file_image copies). The name only names
      // it, but HDF5 refuses one that exists on disk: under `path`, which is a file or nothing.
      const std::string name = path + "/polydem-image-in-memory-" + std::to_string(::getpid());
      if (image->size() > 0 && H5Pset_fapl_core(access, kImageIncrement, 0) >= 0 &&
          H5Pset_file_image(access, const_cast<char*>(image->data()), image->size()) >= 0)
        id_ = H5Fopen(name.c_str(), H5F_ACC_RDONLY, access);
    } else if (image->configure(access, kImageIncrement)) {
      // The root group without times, as every group and dataset below it (restart_group.cpp):
      // the same state makes the same file, byte for byte.
      const hid_t creation = H5Pcreate(H5P_FILE_CREATE);
      H5Pset_obj_track_times(creation, false);
      id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation, access);
      H5Pclose(creation);
    }
    H5Pclose(access);
  }
  ~Hdf5File() { close(); }
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  bool is_open() const { return id_ >= 0; }
  hid_t id() const { return id_; }
  bool close() {
    if (id_ < 0) return true;
    const bool ok = H5Fclose(id_) >= 0;
    id_ = -1;
    return ok;
  }

private:
  hid_t id_ = -1;
};

std::string with_detail(const std::string& message) {
  const std::string detail = hdf5_error_detail();
  return detail.empty() ? message : message + " (HDF5: " + detail + ")";
}

RestartGroup open_root(const Hdf5File& file, const std::string& path) {
  const hid_t root = H5Gopen2(file.id(), "/", H5P_DEFAULT);
  if (root < 0) throw Error(with_detail("restart file '" + path + "': cannot open the root group"));
  return RestartGroup(root, path, "/");
}

void write_sections(const Simulation& sim, const Hdf5File& file, const std::string& path,
                    const std::vector<RestartSection>& sections) {
  const RestartGroup root = open_root(file, path);
  root.set_integer("format_version", kRestartFormatVersion);
  root.set_string("creator", "polydem");
  for (const RestartSection& section : sections)
    section.write(sim, root.create_group(section.name));
}

void check_version(const RestartGroup& root) {
  if (!root.has_attribute("format_version"))
    throw Error("restart file '" + root.file() +
                "' is not a polydem restart file (no format_version attribute)");
  const std::int64_t version = root.get_integer("format_version");
  if (version != kRestartFormatVersion)
    throw Error("restart file '" + root.file() + "' has format version " + std::to_string(version) +
                "; this polydem reads version " + std::to_string(kRestartFormatVersion));
}

// Reads and checks every section of an open file, as read_restart does: returns what would
// install them, and the names of the groups no section knows in `unknown`.
std::vector<RestartInstall> read_sections(const Hdf5File& file, const std::string& path,
                                          const std::vector<RestartSection>& sections,
                                          std::vector<std::string>& unknown) {
  const RestartGroup root = open_root(file, path);
  check_version(root);
  std::vector<RestartInstall> installs;
  for (const RestartSection& section : sections) {
    if (root.has(section.name))
      installs.push_back(section.read(root.group(section.name)));
    else if (section.required)
      root.fail(section.name, "missing group (required)");
    else if (section.absent)
      installs.push_back(section.absent);
  }
  for (const std::string& child : root.children()) {
    const bool known = std::any_of(sections.begin(), sections.end(),
                                   [&](const RestartSection& s) { return s.name == child; });
    if (!known) unknown.push_back(child);
  }
  return installs;
}

// The finished image read back by the reader's own checks, before it goes to disk: a file that
// read_restart would refuse never replaces a good one. The state of every command that succeeds
// holds the reader's rules by construction (tests/commands/test_restart_round_trip.cpp); this
// catches a state broken by an error (a run that blew up leaves non-finite positions) and any
// rule a future change breaks, as an error that keeps the old file, not as a file that the
// next read_restart refuses.
void check_image_reads_back(hdf5::MemoryImage& image, const std::string& path,
                            const std::vector<RestartSection>& sections) {
  std::vector<RestartSection> readers;
  for (const RestartSection& section : sections)
    if (section.read) readers.push_back(section);
  std::vector<std::string> unknown;
  try {
    Hdf5File file(path, Hdf5File::Open::read_image, &image);
    if (!file.is_open()) throw Error(with_detail("cannot open the image in memory"));
    read_sections(file, path, readers, unknown);
  } catch (const Error& error) {
    throw Error("restart file '" + path +
                "' is not written: polydem's reader would refuse the state it holds (" +
                error.what() +
                "): a state left by an error (a run that blew up) cannot be saved, any other is "
                "a bug of polydem (please report it)" +
                (std::filesystem::exists(path) ? " (the old '" + path + "' is kept)" : ""));
  }
}
}  // namespace

void write_restart(const Simulation& sim, const std::string& path) {
  write_restart(sim, path, restart_sections());
}

void write_restart(const Simulation& sim, const std::string& path,
                   const std::vector<RestartSection>& sections, bool read_back) {
  const QuietHdf5Errors quiet;
  refuse_replacing_a_special_file(path);  // before any work
  ensure_parent_directory(path);
  hdf5::MemoryImage image;
  {
    Hdf5File file(path, Hdf5File::Open::create_image, &image);
    if (!file.is_open()) throw Error(with_detail("cannot create restart file '" + path + "'"));
    write_sections(sim, file, path, sections);  // on an error, ~Hdf5File closes the file
    if (!file.close() || image.size() == 0)
      throw Error(with_detail("cannot make restart file '" + path + "' in memory"));
  }
  if (read_back) check_image_reads_back(image, path, sections);
  // Through a new temporary, then renamed over FILE: a failed write leaves the old file and no
  // temporary (io/atomic_file.hpp).
  write_file_atomically(path, image.data(), image.size(), "restart file");
}

std::vector<std::string> read_restart(Simulation& sim, const std::string& path) {
  return read_restart(sim, path, restart_sections());
}

std::vector<std::string> read_restart(Simulation& sim, const std::string& path,
                                      const std::vector<RestartSection>& sections) {
  const QuietHdf5Errors quiet;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error("restart file '" + path + "' is a directory");
  if (!std::filesystem::exists(path, ec)) throw Error("restart file '" + path + "' does not exist");
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("restart file '" + path + "' is not a regular file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw Error(with_detail("restart file '" + path + "' is not an HDF5 file (or is damaged)"));
  std::vector<RestartInstall> installs;
  std::vector<std::string> unknown;
  {
    Hdf5File file(path, Hdf5File::Open::read_disk, nullptr);
    if (!file.is_open())
      throw Error(
          with_detail("cannot open restart file '" + path + "': it is truncated or damaged"));
    installs = read_sections(file, path, sections, unknown);
  }
  // Everything was read and checked: install it.
  for (const RestartInstall& install : installs)
    if (install) install(sim);
  return unknown;
}

void check_restart_file_pattern(const std::string& pattern) {
  const std::size_t star = pattern.find('*');
  if (star != std::string::npos && pattern.find('*', star + 1) != std::string::npos)
    throw Error("restart file name '" + pattern +
                "' has more than one '*' (the step replaces a single '*')");
}

std::string restart_file_name(const std::string& pattern, long step) {
  check_restart_file_pattern(pattern);
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  return pattern.substr(0, star) + std::to_string(step) + pattern.substr(star + 1);
}

std::string latest_restart_file(const std::string& pattern) {
  namespace fs = std::filesystem;
  check_restart_file_pattern(pattern);
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  const fs::path folder = fs::path(pattern).parent_path();
  const std::string name = fs::path(pattern).filename().string();
  const std::size_t name_star = name.find('*');
  if (name_star == std::string::npos)
    throw Error("'*' of restart file '" + pattern + "' must be in the file name");
  const std::string prefix = name.substr(0, name_star), suffix = name.substr(name_star + 1);
  long best = -1;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder.empty() ? "." : folder, ec)) {
    const std::string candidate = entry.path().filename().string();
    if (candidate.size() <= prefix.size() + suffix.size() ||
        candidate.compare(0, prefix.size(), prefix) != 0 ||
        candidate.compare(candidate.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits =
        candidate.substr(prefix.size(), candidate.size() - prefix.size() - suffix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) continue;
    best = std::max(best, std::stol(digits));
  }
  if (best < 0) throw Error("no restart file matches '" + pattern + "'");
  return restart_file_name(pattern, best);
}

}  // namespace polydem
