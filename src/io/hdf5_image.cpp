#include "io/hdf5_image.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace polydem::hdf5 {

MemoryImage::~MemoryImage() { std::free(buffer_); }

bool MemoryImage::configure(hid_t access, std::size_t increment) {
  H5FD_file_image_callbacks_t callbacks = {allocate,  copy,         reallocate, release,
                                           copy_self, release_self, this};
  return H5Pset_fapl_core(access, increment, 0) >= 0 &&
         H5Pset_file_image_callbacks(access, &callbacks) >= 0;
}

void* MemoryImage::allocate(std::size_t size, H5FD_file_image_op_t op, void* self) {
  return reallocate(nullptr, size, op, self);
}

void* MemoryImage::copy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t,
                        void*) {
  return std::memcpy(dest, src, size);
}

void* MemoryImage::reallocate(void* ptr, std::size_t size, H5FD_file_image_op_t op, void* self) {
  auto* image = static_cast<MemoryImage*>(self);
  void* grown = std::realloc(ptr, size);
  if (grown != nullptr &&
      (op == H5FD_FILE_IMAGE_OP_FILE_OPEN || op == H5FD_FILE_IMAGE_OP_FILE_RESIZE)) {
    if (image->closed_ && image->buffer_ != ptr) std::free(image->buffer_);  // a second file
    image->buffer_ = grown;
    image->capacity_ = size;
    image->closed_ = false;
  }
  return grown;
}

herr_t MemoryImage::release(void* ptr, H5FD_file_image_op_t op, void* self) {
  auto* image = static_cast<MemoryImage*>(self);
  if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && ptr == image->buffer_) {
    image->closed_ = true;  // kept: the finished file
    return 0;
  }
  std::free(ptr);
  return 0;
}

std::size_t MemoryImage::size() const {
  // Superblock versions 2 and 3 (HDF5 file format specification II.A): signature (8 bytes),
  // version, size of offsets, size of lengths, flags, then the base, superblock extension and
  // end-of-file addresses, little-endian.
  const auto* bytes = static_cast<const unsigned char*>(buffer_);
  if (!closed_ || capacity_ < 48 || std::memcmp(bytes, "\x89HDF\r\n\x1a\n", 8) != 0 ||
      (bytes[8] != 2 && bytes[8] != 3) || bytes[9] != 8)
    return 0;
  std::uint64_t end = 0;
  for (int k = 7; k >= 0; --k) end = (end << 8) | bytes[28 + k];
  return end <= capacity_ ? static_cast<std::size_t>(end) : 0;
}

}  // namespace polydem::hdf5
