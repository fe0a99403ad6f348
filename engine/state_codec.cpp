#include "engine/state_codec.h"

#include <cstring>
#include <stdexcept>

namespace fsg {

// The snapshot is read back on the machine that wrote it (or one of the same
// endianness); x86-64 and ARM64 are both little-endian.
void StateWriter::raw(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  out_.insert(out_.end(), b, b + n);
}

void StateReader::raw(void* p, std::size_t n) {
  if (n > in_.size() - pos_)
    throw std::invalid_argument(what_ + ": truncated at byte " + std::to_string(pos_));
  std::memcpy(p, in_.data() + pos_, n);
  pos_ += n;
}

std::uint32_t StateReader::u32() { std::uint32_t v; raw(&v, 4); return v; }
std::uint64_t StateReader::u64() { std::uint64_t v; raw(&v, 8); return v; }
std::int64_t StateReader::i64() { std::int64_t v; raw(&v, 8); return v; }
float StateReader::f32() { float v; raw(&v, 4); return v; }
double StateReader::f64() { double v; raw(&v, 8); return v; }

std::string StateReader::str() {
  const std::uint64_t n = count(1);
  std::string s(static_cast<std::size_t>(n), '\0');
  raw(s.data(), s.size());
  return s;
}

std::uint64_t StateReader::count(std::size_t min_size) {
  const std::uint64_t n = u64();
  if (min_size > 0 && n > (in_.size() - pos_) / min_size)
    throw std::invalid_argument(what_ + ": element count " + std::to_string(n) + " at byte " +
                                std::to_string(pos_ - 8) + " exceeds the data");
  return n;
}

void StateReader::finish() const {
  if (pos_ != in_.size()) throw std::invalid_argument(what_ + ": " + std::to_string(in_.size() - pos_) + " trailing bytes");
}

}  // namespace fsg
