// Little-endian binary writer/reader for the engine snapshot (resume). The
// reader checks every length against what is left, so a truncated or corrupt
// snapshot fails with a message instead of reading past the end.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fsg {

class StateWriter {
 public:
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f32(float v) { raw(&v, 4); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void bytes(const std::uint8_t* p, std::size_t n) { raw(p, n); }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  void raw(const void* p, std::size_t n);
  std::vector<std::uint8_t> out_;
};

class StateReader {
 public:
  StateReader(const std::vector<std::uint8_t>& in, std::string what) : in_(in), what_(std::move(what)) {}
  std::uint32_t u32();
  std::uint64_t u64();
  std::int64_t i64();
  float f32();
  double f64();
  std::string str();
  void bytes(std::uint8_t* p, std::size_t n) { raw(p, n); }
  // An element count, checked against the bytes left (each element at least `min_size` bytes).
  std::uint64_t count(std::size_t min_size);
  void finish() const;  // throws unless everything was read

 private:
  void raw(void* p, std::size_t n);
  const std::vector<std::uint8_t>& in_;
  std::size_t pos_{0};
  std::string what_;
};

}  // namespace fsg
