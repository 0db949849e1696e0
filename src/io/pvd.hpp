#pragma once
// A ParaView collection file (.pvd): the list of a dump's snapshot files with the simulation
// time of each, so that ParaView opens the whole series as one time-dependent dataset. The
// collection is rewritten (atomically) after every snapshot, so ParaView can open the series
// while a run is still going.
#include <string>
#include <vector>

namespace polydem {

class PvdCollection {
public:
  struct Entry {
    double time = 0.0;  // simulation time (s)
    std::string file;   // relative to the folder of the .pvd
  };

  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }

  // Appends a snapshot (`dataset_path` as written, i.e. relative to the working folder or
  // absolute) and rewrites the collection file. Throws polydem::Error.
  void add(double time, const std::string& dataset_path);

private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace polydem
