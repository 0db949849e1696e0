#pragma once
// A ParaView collection file (.pvd): the list of a dump's snapshot files with the simulation
// time of each, so that ParaView opens the whole series as one time-dependent dataset, also
// while a run is still going.
//
// The file is the head, one DataSet element per snapshot, and a fixed tail:
//   <?xml version="1.0"?>
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="T" part="0" file="NAME_STEP.vtp"></DataSet>   (VTK's layout)
//     </Collection>
//   </VTKFile>
// Between the last element and the tail the file keeps a reserve of spaces (whitespace inside
// the collection, which XML and ParaView ignore). It is written whole (a new temporary file,
// synced and renamed: io/atomic_file.hpp), with a reserve as large as the rest of the file (at
// least kPvdMinReserve), and kept open; each later snapshot writes its element into the reserve,
// in place: first with a space for its opening '<' (character data until then), in pieces that
// each stay within one 4 KiB page and never cut an entity, then the '<' alone. A process killed
// at any moment (the kernel completes or drops a write page by page) therefore leaves a
// well-formed collection: every element complete, at most one snapshot's text as character
// data. When the reserve is used up the file is written whole again with a reserve twice as
// large, so a snapshot's cost does not grow with the series (linear in the number of snapshots;
// before 2026-12-14 every snapshot rewrote and synced the whole file: 4000 snapshots of 3
// grains' walls took 50 s, 19.5 s now, nearly all of it VTK writing the snapshots themselves).
// A write that fails puts the reserve's spaces back. The file is synced at the end of every run
// (sync()), not after every snapshot: a crash of the machine may lose the entries of the run in
// progress, as it may lose the snapshots themselves (never synced).
#include <string>
#include <vector>

namespace polydem {

constexpr long kPvdMinReserve = 4096;  // bytes

class PvdCollection {
public:
  struct Entry {
    double time = 0.0;  // simulation time (s)
    std::string file;   // relative to the folder of the .pvd
  };

  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  ~PvdCollection();
  PvdCollection(const PvdCollection&) = delete;
  PvdCollection& operator=(const PvdCollection&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }
  // Bytes written to the file so far (whole writes and snapshots' lines): the cost of a series,
  // linear in its length (a test checks it without a clock).
  long bytes_written() const { return bytes_written_; }

  // Continues the collection in the file, if there is one: reads its entries and keeps those up
  // to `time` (the later ones belong to a run that the state being continued did not see), then
  // rewrites the file with them. Throws polydem::Error naming the file when it is not a
  // collection. Without a file, nothing happens (the first snapshot makes one).
  void continue_file(double time);
  // Drops the entries after `time` (the state went back: read_restart of an earlier state) and
  // rewrites the file; nothing when none is later.
  void drop_after(double time);

  // Appends a snapshot (`dataset_path` as written, i.e. relative to the working folder or
  // absolute) and writes it to the file. Throws polydem::Error.
  void add(double time, const std::string& dataset_path);
  // Flushes the file to disk (fsync); throws polydem::Error naming it when that fails.
  void sync();

private:
  void rewrite();
  void close();
  std::string path_;
  std::vector<Entry> entries_;
  int fd_ = -1;           // the file, open once written
  long cursor_ = 0;       // where the next element goes: the reserve's start
  long reserve_end_ = 0;  // where the reserve ends and the tail begins
  long bytes_written_ = 0;
};

}  // namespace polydem
