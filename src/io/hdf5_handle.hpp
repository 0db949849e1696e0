#pragma once
// Internal to the restart-file code (restart*.cpp): an owning HDF5 identifier and the two
// helpers shared by attribute and dataset code. Not for other layers: they see RestartGroup.
#include <hdf5.h>

#include <algorithm>
#include <cstddef>
#include <string>

namespace polydem::hdf5 {

// An owned HDF5 identifier of any kind, closed with H5Idec_ref (which closes objects of every
// type) unless the library already closed it (files are opened with H5F_CLOSE_STRONG).
class Handle {
public:
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() {
    if (id_ >= 0 && H5Iis_valid(id_) > 0) H5Idec_ref(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

private:
  hid_t id_;
};

// Writes an attribute of `count` values (or one scalar) on an object (group or dataset).
inline bool write_attribute(hid_t location, const std::string& name, hid_t file_type,
                            hid_t memory_type, const void* data, hsize_t count, bool scalar) {
  Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr));
  if (!space.valid()) return false;
  Handle attribute(
      H5Acreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  return attribute.valid() && H5Awrite(attribute.get(), memory_type, data) >= 0;
}

// Fixed-length, null-terminated UTF-8 string type of `size` bytes.
inline hid_t string_type(std::size_t size) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(size, 1));
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace polydem::hdf5
