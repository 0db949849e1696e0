#include "io/restart_group.hpp"

#include <type_traits>

#include "io/hdf5_handle.hpp"
#include "util/error.hpp"

namespace polydem {

using hdf5::Handle;
using hdf5::string_type;
using hdf5::write_attribute;

static_assert(std::is_same<hid_t, std::int64_t>::value, "RestartGroup stores hid_t as int64");

std::string hdf5_error_detail() {
  std::string detail;
  // Walking upward starts at the innermost function, where the error was found: its
  // description is the specific one ("truncated file: eof = ...").
  auto innermost = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
    if (n == 0 && error->desc) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail;
}

QuietHdf5Errors::QuietHdf5Errors() {
  H5E_auto2_t function = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &function, &previous_data_);
  previous_function_ = reinterpret_cast<void*>(function);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietHdf5Errors::~QuietHdf5Errors() {
  H5Eset_auto2(H5E_DEFAULT, reinterpret_cast<H5E_auto2_t>(previous_function_), previous_data_);
}

RestartGroup::RestartGroup(std::int64_t id, std::string file, std::string path)
    : id_(new std::int64_t(id),
          [](const std::int64_t* p) {
            Handle close(*p);
            delete p;
          }),
      file_(std::move(file)),
      path_(std::move(path)) {}

std::string RestartGroup::child_path(const std::string& name) const {
  if (name.empty()) return path_;
  return path_ == "/" ? "/" + name : path_ + "/" + name;
}

void RestartGroup::fail(const std::string& name, const std::string& what) const {
  const std::string detail = hdf5_error_detail();
  throw Error("restart file '" + file_ + "': " + child_path(name) + ": " + what +
              (detail.empty() ? "" : " (HDF5: " + detail + ")"));
}

// ---------------------------------------------------------------- structure

bool RestartGroup::has(const std::string& name) const {
  return H5Lexists(*id_, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> RestartGroup::children() const {
  H5G_info_t info;
  if (H5Gget_info(*id_, &info) < 0) fail("", "cannot list the group");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t size =
        H5Lget_name_by_idx(*id_, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (size < 0) fail("", "cannot list the group");
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(*id_, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

RestartGroup RestartGroup::create_group(const std::string& name) const {
  // No creation and modification times: the same state gives the same file, byte for byte.
  Handle properties(H5Pcreate(H5P_GROUP_CREATE));
  if (!properties.valid() || H5Pset_obj_track_times(properties.get(), false) < 0)
    fail(name, "cannot create the group");
  const hid_t id = H5Gcreate2(*id_, name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT);
  if (id < 0) fail(name, "cannot create the group");
  return RestartGroup(id, file_, child_path(name));
}

RestartGroup RestartGroup::group(const std::string& name) const {
  if (!has(name)) fail(name, "missing group");
  const hid_t id = H5Gopen2(*id_, name.c_str(), H5P_DEFAULT);
  if (id < 0) fail(name, "cannot open the group");
  return RestartGroup(id, file_, child_path(name));
}

RestartGroup RestartGroup::root() const {
  const hid_t id = H5Gopen2(*id_, "/", H5P_DEFAULT);
  if (id < 0) fail("", "cannot open the root group");
  return RestartGroup(id, file_, "/");
}

// ---------------------------------------------------------------- attributes

void RestartGroup::set_double(const std::string& name, double value) const {
  if (!write_attribute(*id_, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1, true))
    fail(name, "cannot write the attribute");
}

void RestartGroup::set_doubles(const std::string& name, const std::vector<double>& values) const {
  if (!write_attribute(*id_, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(),
                       false))
    fail(name, "cannot write the attribute");
}

void RestartGroup::set_integer(const std::string& name, std::int64_t value) const {
  if (!write_attribute(*id_, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, 1, true))
    fail(name, "cannot write the attribute");
}

void RestartGroup::set_string(const std::string& name, const std::string& value) const {
  Handle type(string_type(value.size() + 1));
  if (!write_attribute(*id_, name, type.get(), type.get(), value.c_str(), 1, true))
    fail(name, "cannot write the attribute");
}

bool RestartGroup::has_attribute(const std::string& name) const {
  return H5Aexists(*id_, name.c_str()) > 0;
}

namespace {

// Opens attribute `name` of class `type_class` holding `count` values; returns its id or fails.
hid_t open_attribute(const RestartGroup& group, hid_t location, const std::string& name,
                     H5T_class_t type_class, std::size_t count) {
  if (H5Aexists(location, name.c_str()) <= 0) group.fail(name, "missing attribute");
  const hid_t attribute = H5Aopen(location, name.c_str(), H5P_DEFAULT);
  if (attribute < 0) group.fail(name, "cannot open the attribute");
  Handle type(H5Aget_type(attribute));
  Handle space(H5Aget_space(attribute));
  const hssize_t points = space.valid() ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (!type.valid() || H5Tget_class(type.get()) != type_class ||
      points != static_cast<hssize_t>(count)) {
    Handle close(attribute);
    group.fail(name, "attribute of the wrong type or size");
  }
  return attribute;
}

}  // namespace

double RestartGroup::get_double(const std::string& name) const {
  Handle attribute(open_attribute(*this, *id_, name, H5T_FLOAT, 1));
  double value = 0.0;
  if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(name, "cannot read the attribute");
  return value;
}

std::vector<double> RestartGroup::get_doubles(const std::string& name, std::size_t count) const {
  Handle attribute(open_attribute(*this, *id_, name, H5T_FLOAT, count));
  std::vector<double> values(count);
  if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    fail(name, "cannot read the attribute");
  return values;
}

std::int64_t RestartGroup::get_integer(const std::string& name) const {
  Handle attribute(open_attribute(*this, *id_, name, H5T_INTEGER, 1));
  std::int64_t value = 0;
  if (H5Aread(attribute.get(), H5T_NATIVE_INT64, &value) < 0)
    fail(name, "cannot read the attribute");
  return value;
}

std::string RestartGroup::get_string(const std::string& name) const {
  Handle attribute(open_attribute(*this, *id_, name, H5T_STRING, 1));
  Handle stored(H5Aget_type(attribute.get()));
  if (H5Tis_variable_str(stored.get()) > 0) {
    // Written by another program (h5py writes variable-length strings).
    Handle type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attribute.get(), type.get(), &text) < 0) fail(name, "cannot read the attribute");
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(stored.get());
  Handle type(string_type(size));
  std::string buffer(size + 1, '\0');
  if (H5Aread(attribute.get(), type.get(), buffer.data()) < 0)
    fail(name, "cannot read the attribute");
  return std::string(buffer.c_str());
}

}  // namespace polydem
