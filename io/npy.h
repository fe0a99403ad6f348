// NumPy arrays from untrusted files: `.npy` (format versions 1, 2 and 3) and
// `.npz` (a zip of `.npy` members, stored or deflated), as numpy.save and
// numpy.savez[_compressed] write them. Used by the readers of the seed paper's
// reference outputs (docs/interchange.md, "HHOpenFunGraph").
//
// The header reader is strict: magic, version, a little-endian (or
// byte-order-free) dtype among bool, uint8, int32, int64, float32 and float64,
// a shape, and fortran_order (Fortran-ordered arrays are transposed to C order
// on reading). Anything else, and every size that does not add up, is refused
// with an InputError naming the file, the array and the field:
//
//   map_nodes.npz: point_offsets: descr: dtype '<f8' is float64, expected int64
//
// Limits bound what a hostile file can make the reader allocate. The zip
// library stays inside npy.cpp.
#pragma once

#include "io/input_error.h"

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fsg::io {

enum class NpyDtype { Bool, UInt8, Int32, Int64, Float32, Float64 };
const char* to_string(NpyDtype t);  // "bool", "uint8", ..., "float64"
std::size_t item_size(NpyDtype t);

struct NpyLimits {
  std::uint64_t max_array_bytes{1ull << 30};  // one array's data
  std::uint64_t max_total_bytes{2ull << 30};  // all arrays read from one archive
  std::size_t max_members{4096};              // entries of one archive
  std::size_t max_dims{8};
};

// One array, its data in C order, little-endian.
class NpyArray {
 public:
  NpyArray() = default;
  const std::string& where() const { return where_; }  // "FILE: NAME", the prefix of its errors
  NpyDtype dtype() const { return dtype_; }
  const std::vector<std::size_t>& shape() const { return shape_; }
  std::size_t ndim() const { return shape_.size(); }
  std::size_t dim(std::size_t k) const { return shape_.at(k); }
  std::size_t count() const;  // number of elements

  // Throws "FILE: NAME: descr: dtype is float64, expected float32" unless the dtype is one of `allowed`.
  void expect_dtype(std::initializer_list<NpyDtype> allowed) const;
  // Throws "FILE: NAME: shape: (3, 4) has 2 dimensions, expected 3" / "... dimension 1 is 4, expected 3".
  // A negative entry of `dims` matches any size.
  void expect_shape(std::initializer_list<long long> dims) const;

  // Element i (flat, C order), converted: any numeric dtype to double;
  // integers (and bool) to int64 (a float dtype is refused by expect_dtype first).
  double number(std::size_t i) const;
  std::int64_t integer(std::size_t i) const;
  bool flag(std::size_t i) const { return integer(i) != 0; }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;

 private:
  friend NpyArray parse_npy(std::string_view, const std::string&, const NpyLimits&);
  std::string where_;
  NpyDtype dtype_{NpyDtype::Float32};
  std::vector<std::size_t> shape_;
  std::vector<unsigned char> data_;
};

// Parses a whole `.npy` document; `where` ("FILE: NAME") starts every message.
NpyArray parse_npy(std::string_view bytes, const std::string& where, const NpyLimits& limits = {});

// A `.npz` archive, read from memory (the whole file is read first, at most
// 1 GiB); its members are decompressed one at a time on request.
class NpzArchive {
 public:
  static NpzArchive open_file(const std::string& path, const NpyLimits& limits = {});
  // `source` names the archive in messages (usually its path).
  static NpzArchive from_bytes(std::string bytes, const std::string& source, const NpyLimits& limits = {});
  NpzArchive(NpzArchive&&) noexcept;
  NpzArchive& operator=(NpzArchive&&) noexcept;
  ~NpzArchive();

  const std::string& source() const;
  // Array names ("boxes" for the member "boxes.npy"), in archive order.
  const std::vector<std::string>& names() const;
  bool has(const std::string& name) const;
  // Throws "FILE: NAME: missing array (the archive has: a, b, c)" when absent.
  NpyArray read(const std::string& name) const;

 private:
  struct Impl;
  explicit NpzArchive(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsg::io
