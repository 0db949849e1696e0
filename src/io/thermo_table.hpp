#pragma once
// The plain table of thermo rows (`thermo_modify table FILE`), the file that tools/ and numpy
// read (manual/formats.md):
//   - whitespace-separated text, the first line the column names, one row per output step;
//   - each step once: a step that ends one run and starts the next is one row;
//   - never ragged: the columns are fixed when the first row is written and stay so (a later
//     thermo_style changes the screen and the log only);
//   - a last text column `stage`: what produced the row (consolidate, shear, run).
// Numbers have 10 significant digits (the screen's 7 are for reading). Rows are flushed as
// they are written unless flushing is off, so `tail -f` follows a run; a failed write (a full
// disk) is an error naming the file, never a silently truncated table, and the file is cut
// back to its last complete row.
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace polydem {

class ThermoTable {
public:
  // Creates (truncates) the file, and its folder if missing. Throws polydem::Error.
  explicit ThermoTable(std::string path);
  // Continues the table in `path`, a file this class wrote (its first line the column names,
  // `step` among them, and `stage`): keeps its columns and its rows except the trailing ones of
  // steps after `step` (rows of a run that the state being continued did not see), cuts the file
  // after the last row kept and appends to it; the row of `step` itself, when it is the last
  // kept, is not written again. Throws polydem::Error naming the file when it is not such a
  // table.
  struct Continued {};
  ThermoTable(std::string path, long step, Continued);
  ~ThermoTable();
  ThermoTable(const ThermoTable&) = delete;
  ThermoTable& operator=(const ThermoTable&) = delete;

  const std::string& path() const { return path_; }
  bool has_columns() const { return !columns_.empty(); }
  const std::vector<std::string>& columns() const { return columns_; }

  // Writes the row of `step` unless it is the last step written. The first row fixes the
  // columns to `keywords` and writes the header; `value` gives a column's value by keyword.
  void write_row(long step, const std::vector<std::string>& keywords,
                 const std::function<double(const std::string&)>& value, const std::string& stage,
                 bool flush);
  // Flushes what is buffered; throws polydem::Error naming the file when it cannot be written.
  void flush();

private:
  void check(const char* doing);
  std::string path_;
  std::ofstream out_;
  std::vector<std::string> columns_;
  long last_step_ = -1;
  bool written_ = false;        // a row was written (last_step_ is valid)
  std::uintmax_t pending_ = 0;  // bytes written since the last successful flush
  std::uintmax_t on_disk_ = 0;  // bytes known to be in the file: complete rows
};

}  // namespace polydem
