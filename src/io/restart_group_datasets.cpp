// RestartGroup: datasets (the structure and attributes are in restart_group.cpp).
#include <cstring>

#include "io/hdf5_handle.hpp"
#include "io/restart_group.hpp"

namespace polydem {

using hdf5::Handle;
using hdf5::string_type;
using hdf5::write_attribute;

namespace {
// Datasets are chunked (the Fletcher-32 filter needs chunks) in blocks of up to this many rows.
constexpr hsize_t kChunkRows = 65536;
}  // namespace

namespace {

// Creates dataset `name` of rows x columns (1-D when columns == 1), chunked with the Fletcher-32
// checksum, and writes `data` (rows * columns values of memory_type) into it.
bool write_dataset(hid_t location, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, std::size_t rows, std::size_t columns) {
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t dims[2] = {rows, columns};
  Handle space(H5Screate_simple(rank, dims, nullptr));
  Handle properties(H5Pcreate(H5P_DATASET_CREATE));
  if (!space.valid() || !properties.valid()) return false;
  if (H5Pset_obj_track_times(properties.get(), false) < 0) return false;  // reproducible bytes
  if (rows > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(rows, kChunkRows), columns};
    if (H5Pset_chunk(properties.get(), rank, chunk) < 0 || H5Pset_fletcher32(properties.get()) < 0)
      return false;
  }
  Handle dataset(H5Dcreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                            properties.get(), H5P_DEFAULT));
  if (!dataset.valid()) return false;
  return rows == 0 ||
         H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
}

}  // namespace

void RestartGroup::write_doubles(const std::string& name, const std::vector<double>& values,
                                 std::size_t columns, const std::string& units) const {
  if (!write_dataset(*id_, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(),
                     values.size() / columns, columns))
    fail(name, "cannot write the dataset");
  if (units.empty()) return;
  Handle dataset(H5Dopen2(*id_, name.c_str(), H5P_DEFAULT));
  Handle type(string_type(units.size() + 1));
  if (!dataset.valid() ||
      !write_attribute(dataset.get(), "units", type.get(), type.get(), units.c_str(), 1, true))
    fail(name, "cannot write the units attribute");
}

void RestartGroup::write_integers(const std::string& name, const std::vector<std::int64_t>& values,
                                  std::size_t columns) const {
  if (!write_dataset(*id_, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values.data(),
                     values.size() / columns, columns))
    fail(name, "cannot write the dataset");
}

void RestartGroup::write_unsigned(const std::string& name,
                                  const std::vector<std::uint64_t>& values) const {
  if (!write_dataset(*id_, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, values.data(), values.size(), 1))
    fail(name, "cannot write the dataset");
}

void RestartGroup::write_strings(const std::string& name,
                                 const std::vector<std::string>& values) const {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> packed(values.size() * width, '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::memcpy(packed.data() + k * width, values[k].data(), values[k].size());
  Handle type(string_type(width));
  if (!write_dataset(*id_, name, type.get(), type.get(), packed.data(), values.size(), 1))
    fail(name, "cannot write the dataset");
}

namespace {

// Checks the type class and the shape of an open dataset; returns what is wrong, or "".
std::string check_dataset(hid_t dataset, H5T_class_t type_class, std::size_t columns,
                          std::size_t expected_rows, std::size_t& rows) {
  Handle type(H5Dget_type(dataset));
  if (!type.valid() || H5Tget_class(type.get()) != type_class) return "dataset of the wrong type";
  Handle space(H5Dget_space(dataset));
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    return "dataset of the wrong rank";
  const std::size_t found_columns = rank == 1 ? 1 : static_cast<std::size_t>(dims[1]);
  if (found_columns != columns)
    return "expected " + std::to_string(columns) + " columns, found " +
           std::to_string(found_columns);
  rows = static_cast<std::size_t>(dims[0]);
  if (expected_rows != RestartGroup::kAnyRows && rows != expected_rows)
    return "expected " + std::to_string(expected_rows) + " rows, found " + std::to_string(rows);
  return "";
}

// Opens dataset `name` and checks it; returns its id (owned by the caller) or fails.
hid_t open_dataset(const RestartGroup& group, hid_t location, const std::string& name,
                   H5T_class_t type_class, std::size_t columns, std::size_t expected_rows,
                   std::size_t& rows) {
  if (H5Lexists(location, name.c_str(), H5P_DEFAULT) <= 0) group.fail(name, "missing dataset");
  const hid_t dataset = H5Dopen2(location, name.c_str(), H5P_DEFAULT);
  if (dataset < 0) group.fail(name, "cannot open the dataset");
  const std::string problem = check_dataset(dataset, type_class, columns, expected_rows, rows);
  if (!problem.empty()) {
    H5Dclose(dataset);
    group.fail(name, problem);
  }
  return dataset;
}

template <class T>
std::vector<T> read_numbers(const RestartGroup& group, hid_t location, const std::string& name,
                            H5T_class_t type_class, hid_t memory_type, std::size_t columns,
                            std::size_t expected_rows) {
  std::size_t rows = 0;
  Handle dataset(open_dataset(group, location, name, type_class, columns, expected_rows, rows));
  std::vector<T> values(rows * columns);
  // Reading verifies the Fletcher-32 checksum of every chunk: damaged data fail here.
  if (rows > 0 &&
      H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    group.fail(name, "cannot read the dataset (damaged file?)");
  return values;
}

}  // namespace

std::size_t RestartGroup::rows(const std::string& name) const {
  if (!has(name)) fail(name, "missing dataset");
  Handle dataset(H5Dopen2(*id_, name.c_str(), H5P_DEFAULT));
  if (!dataset.valid()) fail(name, "cannot open the dataset");
  Handle space(H5Dget_space(dataset.get()));
  hsize_t dims[2] = {0, 0};
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) < 1 ||
      H5Sget_simple_extent_ndims(space.get()) > 2 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    fail(name, "dataset of the wrong rank");
  return static_cast<std::size_t>(dims[0]);
}

std::vector<double> RestartGroup::read_doubles(const std::string& name, std::size_t columns,
                                               std::size_t expected_rows) const {
  return read_numbers<double>(*this, *id_, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, columns,
                              expected_rows);
}

std::vector<std::int64_t> RestartGroup::read_integers(const std::string& name, std::size_t columns,
                                                      std::size_t expected_rows) const {
  return read_numbers<std::int64_t>(*this, *id_, name, H5T_INTEGER, H5T_NATIVE_INT64, columns,
                                    expected_rows);
}

std::vector<std::uint64_t> RestartGroup::read_unsigned(const std::string& name,
                                                       std::size_t expected_rows) const {
  return read_numbers<std::uint64_t>(*this, *id_, name, H5T_INTEGER, H5T_NATIVE_UINT64, 1,
                                     expected_rows);
}

std::vector<std::string> RestartGroup::read_strings(const std::string& name,
                                                    std::size_t expected_rows) const {
  std::size_t rows = 0;
  Handle dataset(open_dataset(*this, *id_, name, H5T_STRING, 1, expected_rows, rows));
  Handle stored(H5Dget_type(dataset.get()));
  std::vector<std::string> values;
  if (rows == 0) return values;
  if (H5Tis_variable_str(stored.get()) > 0) {
    Handle type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), H5T_VARIABLE);
    std::vector<char*> texts(rows, nullptr);
    if (H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) < 0)
      fail(name, "cannot read the dataset (damaged file?)");
    for (char* text : texts) {
      values.emplace_back(text ? text : "");
      H5free_memory(text);
    }
    return values;
  }
  const std::size_t width = H5Tget_size(stored.get());
  Handle type(string_type(width));
  std::vector<char> packed(rows * width + 1, '\0');
  if (H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()) < 0)
    fail(name, "cannot read the dataset (damaged file?)");
  for (std::size_t k = 0; k < rows; ++k) {
    const char* start = packed.data() + k * width;
    values.emplace_back(start, strnlen(start, width));
  }
  return values;
}

}  // namespace polydem
