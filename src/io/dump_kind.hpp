#pragma once
// What a dump writes: a dump kind turns the current state into one VTK polydata snapshot.
// Kinds are small classes behind a factory keyed by the kind name (`dump ID KIND N FILE`).
// Adding a kind is one class in its own file plus one
// line in the table of dump_kinds.cpp; the writer, the file names and the .pvd collection are
// shared by every kind.
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace polydem {

class Simulation;

class DumpKind {
public:
  virtual ~DumpKind() = default;
  virtual std::string name() const = 0;
  // The snapshot of the current state. Read-only on the simulation; called on due steps only.
  virtual vtkSmartPointer<vtkPolyData> snapshot(const Simulation& sim) const = 0;
};

using DumpKindFactory = std::unique_ptr<DumpKind> (*)();

// Names of the known kinds, in the order of the table.
std::vector<std::string> dump_kind_names();
// A new kind by name; throws polydem::Error listing the known kinds for an unknown name.
std::unique_ptr<DumpKind> make_dump_kind(const std::string& name);

// The built-in kinds (one file each).
std::unique_ptr<DumpKind> make_particles_dump();  // dump_particles.cpp
std::unique_ptr<DumpKind> make_contacts_dump();   // dump_contacts.cpp
std::unique_ptr<DumpKind> make_walls_dump();      // dump_walls.cpp
std::unique_ptr<DumpKind> make_pores_dump();      // dump_pores.cpp

}  // namespace polydem
