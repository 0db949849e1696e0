#pragma once
// HDF5 restart files (`write_restart FILE`, `read_restart FILE`, `restart N FILE`); the layout is
// in manual/formats.md. A file is a root group with the attribute format_version and one group
// per section (model, shapes, materials, particles, contacts, walls, clock, random, ...).
//
// Extension point: a part of the engine with state of its own (the laboratory stage, the pore
// network) adds one RestartSection to the list of restart_sections() and touches no other
// section, so the format of the other groups does not change. A reader ignores a group it does
// not know (a file from a newer polydem), fails on a missing required group and leaves the
// state of a missing optional group to the section's `absent` function.
//
// Reading is all or nothing: every section first reads and checks its group without touching
// the simulation and returns a function that installs what it read; the installers run only
// when every section has been read, so a bad file leaves the simulation as it was.
#include <functional>
#include <string>
#include <vector>

#include "io/restart_group.hpp"

namespace polydem {

class Simulation;

constexpr int kRestartFormatVersion = 1;

// Installs state read from a file into the simulation; must not throw.
using RestartInstall = std::function<void(Simulation&)>;

struct RestartSection {
  std::string name;      // the group under the root: "particles" is /particles
  bool required = true;  // false for parts added after version 1 (older files lack them)
  // Writes the part into its (new, empty) group.
  std::function<void(const Simulation&, const RestartGroup&)> write;
  // Reads and checks the group (through group.root() it may look at other groups, for sizes);
  // throws polydem::Error (via group.fail) on bad content; never changes the simulation.
  std::function<RestartInstall(const RestartGroup&)> read;
  // For an optional section whose group is absent: what to install instead (null: nothing).
  RestartInstall absent;
};

// The sections of a polydem restart file, in the order they are written and installed: a
// section may rely on the ones before it having been installed (particles after shapes).
std::vector<RestartSection> restart_sections();

// Writes the restart file atomically: made in memory, read back by the readers' checks (a state
// they refuse is an error, and nothing is written), then to a new temporary file, closed and
// renamed over FILE (io/atomic_file.hpp). Creates a missing folder. Throws polydem::Error naming
// the file.
// With a list of sections, the image is read back by those of them that have a reader (a section
// without one stands for a newer file's, which a reader ignores); `read_back` false writes a file
// without that check, for tests that make a file the reader must refuse.
void write_restart(const Simulation& sim, const std::string& path);
void write_restart(const Simulation& sim, const std::string& path,
                   const std::vector<RestartSection>& sections, bool read_back = true);

// Replaces the model and state of `sim` by the file's (writers such as thermo and dumps are
// kept). A missing, truncated, damaged or wrong-version file throws polydem::Error naming the
// file and leaves `sim` unchanged. Returns the names of groups it did not know (ignored).
std::vector<std::string> read_restart(Simulation& sim, const std::string& path);
std::vector<std::string> read_restart(Simulation& sim, const std::string& path,
                                      const std::vector<RestartSection>& sections);

// `*` in a restart file name is replaced by the step (as in LAMMPS): one file per checkpoint.
// A name with more than one `*` is refused (polydem::Error), here and by the two below.
std::string restart_file_name(const std::string& pattern, long step);
void check_restart_file_pattern(const std::string& pattern);
// The existing file of `pattern` with the largest step in place of `*` (as LAMMPS's
// read_restart); `pattern` itself when it has no `*`. Throws polydem::Error when none exists.
std::string latest_restart_file(const std::string& pattern);

}  // namespace polydem
