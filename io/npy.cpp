#include "io/npy.h"

#include "io/file.h"

#include <zip.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "io/npy.cpp reads little-endian arrays by memcpy: a big-endian host needs byte swapping here"
#endif

namespace fsg::io {

const char* to_string(NpyDtype t) {
  switch (t) {
    case NpyDtype::Bool: return "bool";
    case NpyDtype::UInt8: return "uint8";
    case NpyDtype::Int32: return "int32";
    case NpyDtype::Int64: return "int64";
    case NpyDtype::Float32: return "float32";
    case NpyDtype::Float64: return "float64";
  }
  return "?";
}

std::size_t item_size(NpyDtype t) {
  switch (t) {
    case NpyDtype::Bool:
    case NpyDtype::UInt8: return 1;
    case NpyDtype::Int32:
    case NpyDtype::Float32: return 4;
    case NpyDtype::Int64:
    case NpyDtype::Float64: return 8;
  }
  return 1;
}

namespace {

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  if (shape.size() == 1) s += ",";
  return s + ")";
}

// The header is a Python dict literal with the keys descr, fortran_order and
// shape: {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& where) : s_(text), where_(where) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + ": header: " + what + " (at offset " + std::to_string(pos_) + " of '" +
                     std::string(s_.substr(0, 120)) + "')");
  }
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n')) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  std::string string_literal() {
    skip_space();
    if (pos_ >= s_.size() || (s_[pos_] != '\'' && s_[pos_] != '"')) fail("expected a quoted string");
    const char q = s_[pos_++];
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != q) {
      if (s_[pos_] == '\\') fail("escapes are not allowed in header strings");
      ++pos_;
    }
    if (pos_ >= s_.size()) fail("unterminated string");
    return std::string(s_.substr(start, pos_++ - start));
  }
  bool boolean() {
    skip_space();
    for (const auto& [word, v] : {std::pair<std::string_view, bool>{"True", true}, {"False", false}})
      if (s_.substr(pos_, word.size()) == word) {
        pos_ += word.size();
        return v;
      }
    fail("expected True or False");
  }
  std::vector<std::size_t> tuple(std::size_t max_dims) {
    expect('(');
    std::vector<std::size_t> dims;
    while (!eat(')')) {
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] < '0' || s_[pos_] > '9') fail("expected a non-negative integer dimension");
      std::uint64_t v = 0;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
        if (v > (std::numeric_limits<std::uint64_t>::max() - 9) / 10) fail("dimension is too large");
        v = v * 10 + static_cast<std::uint64_t>(s_[pos_++] - '0');
      }
      if (s_.substr(pos_, 1) == "L") ++pos_;  // Python 2 longs
      dims.push_back(static_cast<std::size_t>(v));
      if (dims.size() > max_dims) fail("more than " + std::to_string(max_dims) + " dimensions");
      if (!eat(',')) {
        expect(')');
        break;
      }
    }
    return dims;
  }
  bool at_end() {
    skip_space();
    return pos_ == s_.size();
  }

 private:
  std::string_view s_;
  const std::string& where_;
  std::size_t pos_{0};
};

std::optional<NpyDtype> dtype_of(const std::string& descr) {
  // '<' little-endian, '|' not applicable (one byte), '=' native (little here).
  if (descr.size() < 2) return std::nullopt;
  const char order = descr[0];
  const std::string code = descr.substr(1);
  const bool one_byte = code == "b1" || code == "u1";
  if (one_byte) {
    if (order != '|' && order != '<' && order != '=') return std::nullopt;
    return code == "b1" ? NpyDtype::Bool : NpyDtype::UInt8;
  }
  if (order != '<' && order != '=') return std::nullopt;
  if (code == "i4") return NpyDtype::Int32;
  if (code == "i8") return NpyDtype::Int64;
  if (code == "f4") return NpyDtype::Float32;
  if (code == "f8") return NpyDtype::Float64;
  return std::nullopt;
}

std::uint32_t read_le(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}

}  // namespace

std::size_t NpyArray::count() const {
  std::size_t n = 1;
  for (std::size_t d : shape_) n *= d;
  return n;
}

void NpyArray::fail(const std::string& field, const std::string& what) const {
  throw InputError(where_ + ": " + field + ": " + what);
}

void NpyArray::expect_dtype(std::initializer_list<NpyDtype> allowed) const {
  if (std::find(allowed.begin(), allowed.end(), dtype_) != allowed.end()) return;
  std::string list;
  for (NpyDtype t : allowed) list += std::string(list.empty() ? "" : " or ") + to_string(t);
  fail("descr", std::string("dtype is ") + to_string(dtype_) + ", expected " + list);
}

void NpyArray::expect_shape(std::initializer_list<long long> dims) const {
  if (shape_.size() != dims.size())
    fail("shape", shape_text(shape_) + " has " + std::to_string(shape_.size()) + " dimension" +
                      (shape_.size() == 1 ? "" : "s") + ", expected " + std::to_string(dims.size()));
  std::size_t k = 0;
  for (long long d : dims) {
    if (d >= 0 && shape_[k] != static_cast<std::size_t>(d))
      fail("shape", shape_text(shape_) + ": dimension " + std::to_string(k) + " is " + std::to_string(shape_[k]) +
                        ", expected " + std::to_string(d));
    ++k;
  }
}

double NpyArray::number(std::size_t i) const {
  const unsigned char* p = data_.data() + i * item_size(dtype_);
  switch (dtype_) {
    case NpyDtype::Float32: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case NpyDtype::Float64: {
      double d;
      std::memcpy(&d, p, 8);
      return d;
    }
    default: return static_cast<double>(integer(i));
  }
}

std::int64_t NpyArray::integer(std::size_t i) const {
  const unsigned char* p = data_.data() + i * item_size(dtype_);
  switch (dtype_) {
    case NpyDtype::Bool: return *p != 0;
    case NpyDtype::UInt8: return *p;
    case NpyDtype::Int32: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case NpyDtype::Int64: {
      std::int64_t v;
      std::memcpy(&v, p, 8);
      return v;
    }
    default: fail("descr", std::string("dtype is ") + to_string(dtype_) + ", expected an integer type");
  }
}

NpyArray parse_npy(std::string_view bytes, const std::string& where, const NpyLimits& limits) {
  constexpr std::string_view kMagic("\x93NUMPY", 6);
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic)
    throw InputError(where + ": magic: not a .npy array (it does not start with \\x93NUMPY)");
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  const int major = u[6], minor = u[7];
  if (major < 1 || major > 3 || minor != 0)
    throw InputError(where + ": version: .npy format version " + std::to_string(major) + "." +
                     std::to_string(minor) + " (expected 1.0, 2.0 or 3.0)");
  const std::size_t len_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + len_bytes) throw InputError(where + ": header: truncated before its length");
  const std::uint64_t header_len = read_le(u + 8, static_cast<int>(len_bytes));
  constexpr std::uint64_t kMaxHeader = 1 << 16;
  if (header_len > kMaxHeader)
    throw InputError(where + ": header: length " + std::to_string(header_len) + " is over " +
                     std::to_string(kMaxHeader) + " bytes");
  const std::size_t data_start = 8 + len_bytes + header_len;
  if (bytes.size() < data_start)
    throw InputError(where + ": header: truncated (" + std::to_string(header_len) + " header bytes declared, " +
                     std::to_string(bytes.size() - 8 - len_bytes) + " present)");
  const std::string_view header = bytes.substr(8 + len_bytes, header_len);
  if (header.empty() || header.back() != '\n') throw InputError(where + ": header: does not end with a newline");
  if (header.find('\0') != std::string_view::npos) throw InputError(where + ": header: contains a NUL byte");

  NpyArray a;
  a.where_ = where;
  HeaderParser p(header, where);
  std::optional<std::string> descr;
  std::optional<bool> fortran;
  std::optional<std::vector<std::size_t>> shape;
  p.expect('{');
  while (!p.eat('}')) {
    const std::string key = p.string_literal();
    p.expect(':');
    if (key == "descr" && !descr) descr = p.string_literal();
    else if (key == "fortran_order" && !fortran) fortran = p.boolean();
    else if (key == "shape" && !shape) shape = p.tuple(limits.max_dims);
    else p.fail("unexpected or repeated key '" + key + "'");
    if (!p.eat(',')) {
      p.expect('}');
      break;
    }
  }
  if (!p.at_end()) p.fail("text after the dictionary");
  if (!descr) throw InputError(where + ": descr: missing from the header");
  if (!fortran) throw InputError(where + ": fortran_order: missing from the header");
  if (!shape) throw InputError(where + ": shape: missing from the header");
  const auto dtype = dtype_of(*descr);
  if (!dtype)
    throw InputError(where + ": descr: dtype '" + *descr +
                     "' is not supported (expected little-endian bool, uint8, int32, int64, float32 or float64)");
  a.dtype_ = *dtype;
  a.shape_ = *shape;

  // Element count and byte size, refusing overflow and the limit before allocating.
  const std::size_t isz = item_size(a.dtype_);
  // An empty array (a zero dimension anywhere) has no data, whatever its other dimensions.
  const bool zero = std::find(a.shape_.begin(), a.shape_.end(), std::size_t{0}) != a.shape_.end();
  std::uint64_t total = zero ? 0 : isz;
  for (std::size_t d : a.shape_) {
    if (zero) break;
    if (total > limits.max_array_bytes / d)
      throw InputError(where + ": shape: " + shape_text(a.shape_) + " of " + to_string(a.dtype_) +
                       " is over the limit of " + std::to_string(limits.max_array_bytes) + " bytes");
    total *= d;
  }
  const std::uint64_t present = bytes.size() - data_start;
  if (present != total)
    throw InputError(where + ": data: shape " + shape_text(a.shape_) + " of " + to_string(a.dtype_) + " needs " +
                     std::to_string(total) + " bytes, the array has " + std::to_string(present));
  const auto* d = u + data_start;
  if (!*fortran || a.shape_.size() < 2) {
    a.data_.assign(d, d + total);
  } else {
    // Fortran order: the first index varies fastest. Write each element at its C-order place.
    a.data_.resize(total);
    const std::size_t n = a.count(), nd = a.shape_.size();
    std::vector<std::size_t> idx(nd, 0), c_stride(nd, 1);
    for (std::size_t k = nd - 1; k-- > 0;) c_stride[k] = c_stride[k + 1] * a.shape_[k + 1];
    for (std::size_t f = 0; f < n; ++f) {
      std::size_t c = 0;
      for (std::size_t k = 0; k < nd; ++k) c += idx[k] * c_stride[k];
      std::memcpy(a.data_.data() + c * isz, d + f * isz, isz);
      for (std::size_t k = 0; k < nd && ++idx[k] == a.shape_[k]; ++k) idx[k] = 0;
    }
  }
  if (a.dtype_ == NpyDtype::Bool)
    for (unsigned char b : a.data_)
      if (b > 1) throw InputError(where + ": data: a bool element is " + std::to_string(b) + " (expected 0 or 1)");
  return a;
}

// ---- .npz -------------------------------------------------------------------

struct NpzArchive::Impl {
  std::string source;
  std::string bytes;  // the archive; libzip reads it in place
  NpyLimits limits;
  zip_t* za{nullptr};
  std::vector<std::string> names;
  std::vector<zip_uint64_t> index;  // per name, the zip entry
  mutable std::uint64_t bytes_read{0};
  ~Impl() {
    if (za) zip_discard(za);
  }
};

NpzArchive::NpzArchive(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NpzArchive::NpzArchive(NpzArchive&&) noexcept = default;
NpzArchive& NpzArchive::operator=(NpzArchive&&) noexcept = default;
NpzArchive::~NpzArchive() = default;

const std::string& NpzArchive::source() const { return impl_->source; }
const std::vector<std::string>& NpzArchive::names() const { return impl_->names; }
bool NpzArchive::has(const std::string& name) const {
  return std::find(impl_->names.begin(), impl_->names.end(), name) != impl_->names.end();
}

NpzArchive NpzArchive::open_file(const std::string& path, const NpyLimits& limits) {
  return from_bytes(read_file(path, "npz archive"), path, limits);
}

NpzArchive NpzArchive::from_bytes(std::string bytes, const std::string& source, const NpyLimits& limits) {
  // libzip opens an empty buffer as an empty archive; a file needs its 22-byte end record.
  if (bytes.size() < 22)
    throw InputError(source + ": zip: not a zip archive (" + std::to_string(bytes.size()) +
                     " bytes, shorter than a zip's end record)");
  auto impl = std::make_unique<Impl>();
  impl->source = source;
  impl->bytes = std::move(bytes);
  impl->limits = limits;
  zip_error_t err;
  zip_error_init(&err);
  zip_source_t* src = zip_source_buffer_create(impl->bytes.data(), impl->bytes.size(), 0, &err);
  if (!src) {
    const std::string m = zip_error_strerror(&err);
    zip_error_fini(&err);
    throw InputError(source + ": zip: " + m);
  }
  impl->za = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &err);
  if (!impl->za) {
    zip_source_free(src);
    const std::string m = zip_error_strerror(&err);
    zip_error_fini(&err);
    throw InputError(source + ": zip: not a readable zip archive (" + m + ")");
  }
  zip_error_fini(&err);
  const zip_int64_t n = zip_get_num_entries(impl->za, 0);
  if (n < 0) throw InputError(source + ": zip: cannot count its entries");
  if (static_cast<std::uint64_t>(n) > limits.max_members)
    throw InputError(source + ": zip: " + std::to_string(n) + " entries, over the limit of " +
                     std::to_string(limits.max_members));
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* raw = zip_get_name(impl->za, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
    if (!raw) throw InputError(source + ": zip: entry " + std::to_string(i) + " has no name");
    std::string name = raw;
    if (name.size() < 5 || name.compare(name.size() - 4, 4, ".npy") != 0)
      throw InputError(source + ": " + name + ": not a .npy member (an .npz holds only NAME.npy entries)");
    name.resize(name.size() - 4);
    if (std::find(impl->names.begin(), impl->names.end(), name) != impl->names.end())
      throw InputError(source + ": " + name + ": two entries with this name");
    impl->names.push_back(std::move(name));
    impl->index.push_back(static_cast<zip_uint64_t>(i));
  }
  return NpzArchive(std::move(impl));
}

NpyArray NpzArchive::read(const std::string& name) const {
  const Impl& m = *impl_;
  const std::string where = m.source + ": " + name;
  const auto it = std::find(m.names.begin(), m.names.end(), name);
  if (it == m.names.end()) {
    std::string list;
    for (const auto& n : m.names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where + ": missing array (the archive has: " + (list.empty() ? "nothing" : list) + ")");
  }
  const zip_uint64_t entry = m.index[static_cast<std::size_t>(it - m.names.begin())];
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(m.za, entry, 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
    throw InputError(where + ": zip: cannot read the entry's size");
  if ((st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method != ZIP_CM_STORE && st.comp_method != ZIP_CM_DEFLATE)
    throw InputError(where + ": zip: compression method " + std::to_string(st.comp_method) +
                     " (expected stored or deflate)");
  if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
    throw InputError(where + ": zip: the entry is encrypted");
  constexpr std::uint64_t kHeaderSlack = (1 << 16) + 16;
  if (st.size > m.limits.max_array_bytes + kHeaderSlack)
    throw InputError(where + ": zip: " + std::to_string(st.size) + " bytes uncompressed, over the limit of " +
                     std::to_string(m.limits.max_array_bytes) + " bytes per array");
  if (m.bytes_read + st.size > m.limits.max_total_bytes)
    throw InputError(where + ": zip: reading it would pass the limit of " + std::to_string(m.limits.max_total_bytes) +
                     " bytes per archive");
  zip_file_t* f = zip_fopen_index(m.za, entry, 0);
  if (!f) throw InputError(where + ": zip: cannot open the entry (" + zip_strerror(m.za) + ")");
  std::string data(static_cast<std::size_t>(st.size), '\0');
  std::size_t got = 0;
  for (;;) {
    // One byte of room past the declared size catches an entry longer than it says.
    char extra;
    char* dst = got < data.size() ? &data[got] : &extra;
    const zip_uint64_t want = got < data.size() ? data.size() - got : 1;
    const zip_int64_t r = zip_fread(f, dst, want);
    if (r < 0) {
      const std::string e = zip_file_strerror(f);
      zip_fclose(f);
      throw InputError(where + ": zip: the entry is corrupt (" + e + ")");
    }
    if (r == 0) break;
    if (got >= data.size()) {
      zip_fclose(f);
      throw InputError(where + ": zip: the entry is longer than its declared " + std::to_string(st.size) + " bytes");
    }
    got += static_cast<std::size_t>(r);
  }
  const int close_rc = zip_fclose(f);
  if (got != data.size())
    throw InputError(where + ": zip: the entry is truncated (" + std::to_string(got) + " of " +
                     std::to_string(st.size) + " bytes)");
  if (close_rc != 0) throw InputError(where + ": zip: the entry failed its checksum");
  m.bytes_read += st.size;
  return parse_npy(data, where, m.limits);
}

}  // namespace fsg::io
