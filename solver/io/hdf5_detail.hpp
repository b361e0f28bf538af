#pragma once
// Internals shared by the HDF5 wrappers (hdf5_handles.cpp: files, groups, datasets;
// hdf5_attributes.cpp: attributes): the file and memory types of each element type, the
// failure that names file, object and HDF5's own reason, and a type's name for messages.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace cgcm::io::h5::detail {

template <class T>
struct Traits;
template <>
struct Traits<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
  static constexpr H5T_class_t cls = H5T_FLOAT;
  static constexpr bool is_signed = true;
  static constexpr const char* name = "float64";
};
template <>
struct Traits<std::uint32_t> {
  static hid_t file() { return H5T_STD_U32LE; }
  static hid_t mem() { return H5T_NATIVE_UINT32; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = false;
  static constexpr const char* name = "uint32";
};
template <>
struct Traits<std::uint64_t> {
  static hid_t file() { return H5T_STD_U64LE; }
  static hid_t mem() { return H5T_NATIVE_UINT64; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = false;
  static constexpr const char* name = "uint64";
};
template <>
struct Traits<std::uint8_t> {
  static hid_t file() { return H5T_STD_U8LE; }
  static hid_t mem() { return H5T_NATIVE_UINT8; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = false;
  static constexpr const char* name = "uint8";
};

// Throws IoError(file, object, what + HDF5's innermost message, if any).
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& object, const std::string& what);
// "uint32", "float64", "string", ... for messages.
[[nodiscard]] std::string describe_type(hid_t t);

}  // namespace cgcm::io::h5::detail
