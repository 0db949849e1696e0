#pragma once
// Internal to the restart-file code: an HDF5 file made in memory (the core driver without a
// backing store) whose finished bytes are kept when it is closed. HDF5 allocates the driver's
// buffer through the callbacks of this object, which hand it over at close instead of freeing
// it; H5Fclose writes the complete file (superblock included) into it first. Building a file
// this way cannot fail for want of disk space, so no HDF5 object is ever left open by a failed
// write (an open file that HDF5 could not flush made polydem crash inside HDF5's shutdown at
// exit), and the bytes then go to disk through plain, checked system calls.
#include <hdf5.h>

#include <cstddef>

namespace polydem::hdf5 {

class MemoryImage {
public:
  MemoryImage() = default;
  ~MemoryImage();
  MemoryImage(const MemoryImage&) = delete;
  MemoryImage& operator=(const MemoryImage&) = delete;

  // Sets the core driver (growing by `increment` bytes) and the callbacks on a file access
  // property list. This object must outlive the file made with it.
  bool configure(hid_t access, std::size_t increment);

  // The file closed last: its bytes, up to the end-of-file address its superblock records; 0
  // bytes while no file was closed, or when the superblock is not one polydem writes (version
  // 2 or 3, 8-byte addresses).
  const char* data() const { return static_cast<const char*>(buffer_); }
  std::size_t size() const;

private:
  static void* allocate(std::size_t size, H5FD_file_image_op_t op, void* self);
  static void* copy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t op,
                    void* self);
  static void* reallocate(void* ptr, std::size_t size, H5FD_file_image_op_t op, void* self);
  static herr_t release(void* ptr, H5FD_file_image_op_t op, void* self);
  static void* copy_self(void* self) { return self; }
  static herr_t release_self(void*) { return 0; }

  void* buffer_ = nullptr;  // the driver's buffer, ours once the file is closed
  std::size_t capacity_ = 0;
  bool closed_ = false;
};

}  // namespace polydem::hdf5
