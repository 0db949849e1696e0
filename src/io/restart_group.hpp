#pragma once
// A thin, typed view of one HDF5 group of a restart file, through the HDF5 C library. It turns
// every HDF5 failure into a polydem::Error that names the file and the object:
//   restart file 'out/dense.h5': /particles/position: expected 2 columns, found 3
// and it is the one place that knows HDF5 types, so restart sections only say what they store.
//
// Conventions of the files (manual/formats.md): settings and single numbers are attributes of
// their group; arrays are datasets, one row per item (1-D for one column, rows x columns
// otherwise), little-endian IEEE doubles and 64-bit integers, each with a `units` attribute
// where it has units, chunked with the Fletcher-32 checksum filter so that a damaged file is
// reported instead of read.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace polydem {

class RestartGroup {
public:
  // An open group: `id` is the HDF5 identifier, owned by the returned object. Used by the
  // restart file code; sections get their groups from it.
  RestartGroup(std::int64_t id, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // "/" for the root, "/particles", ...

  // ---- structure ----
  bool has(const std::string& name) const;  // a child group or dataset of that name
  std::vector<std::string> children() const;
  RestartGroup create_group(const std::string& name) const;
  RestartGroup group(const std::string& name) const;  // throws when missing
  RestartGroup root() const;

  // ---- attributes: settings and single numbers ----
  void set_double(const std::string& name, double value) const;
  void set_doubles(const std::string& name, const std::vector<double>& values) const;
  void set_integer(const std::string& name, std::int64_t value) const;
  void set_string(const std::string& name, const std::string& value) const;
  bool has_attribute(const std::string& name) const;
  double get_double(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name, std::size_t count) const;
  std::int64_t get_integer(const std::string& name) const;
  std::string get_string(const std::string& name) const;

  // ---- datasets: rows x columns, row-major ----
  // `units` (may be empty) is stored as the dataset's `units` attribute.
  void write_doubles(const std::string& name, const std::vector<double>& values,
                     std::size_t columns, const std::string& units) const;
  void write_integers(const std::string& name, const std::vector<std::int64_t>& values,
                      std::size_t columns = 1) const;
  void write_unsigned(const std::string& name, const std::vector<std::uint64_t>& values) const;
  void write_strings(const std::string& name, const std::vector<std::string>& values) const;
  // Number of rows of a dataset (its first dimension).
  std::size_t rows(const std::string& name) const;
  // Read a dataset, checking its rank, its number of columns and, when `expected_rows` is not
  // kAnyRows, its number of rows.
  static constexpr std::size_t kAnyRows = static_cast<std::size_t>(-1);
  std::vector<double> read_doubles(const std::string& name, std::size_t columns,
                                   std::size_t expected_rows = kAnyRows) const;
  std::vector<std::int64_t> read_integers(const std::string& name, std::size_t columns = 1,
                                          std::size_t expected_rows = kAnyRows) const;
  std::vector<std::uint64_t> read_unsigned(const std::string& name,
                                           std::size_t expected_rows = kAnyRows) const;
  std::vector<std::string> read_strings(const std::string& name,
                                        std::size_t expected_rows = kAnyRows) const;

  // Throws polydem::Error "restart file 'FILE': PATH[/name]: what".
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;

private:
  std::string child_path(const std::string& name) const;
  std::shared_ptr<const std::int64_t> id_;  // closes the group when the last copy goes
  std::string file_;
  std::string path_;
};

// Disables HDF5's printing of its error stack for the lifetime of the object and restores the
// previous setting afterwards: failures are reported as polydem::Error messages instead.
class QuietHdf5Errors {
public:
  QuietHdf5Errors();
  ~QuietHdf5Errors();
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

private:
  void* previous_function_ = nullptr;
  void* previous_data_ = nullptr;
};

// The innermost message of HDF5's error stack (for example "truncated file: eof = 800, ..."),
// then clears the stack; empty when the stack is empty.
std::string hdf5_error_detail();

}  // namespace polydem
