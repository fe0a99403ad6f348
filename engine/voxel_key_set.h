// The set of occupied voxel keys of one node's fused cloud: only insert and
// clear are needed (fusion keeps the first point per voxel), so an
// open-addressing table (linear probing, power-of-two capacity, at most half
// full) replaces std::unordered_set's node per key and its pointer chasing,
// the hot spot of fusion. Keys are voxel_key()'s 63-bit values; a slot holds
// key + 1 so 0 can mark it empty.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fsg {

class VoxelKeySet {
 public:
  // True when the key was not in the set (it is now).
  bool insert(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::uint64_t stored = key + 1;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == stored) return false;
      if (slots_[i] == 0) {
        slots_[i] = stored;
        ++size_;
        return true;
      }
    }
  }
  // Empties the set and keeps its memory (a re-voxelised cloud refills it).
  void clear() {
    std::fill(slots_.begin(), slots_.end(), 0);
    size_ = 0;
  }
  // Empties the set and releases its memory (a merged-away node).
  void release() {
    std::vector<std::uint64_t>().swap(slots_);
    size_ = 0;
  }
  std::size_t size() const { return size_; }

 private:
  static std::size_t mix(std::uint64_t x) {  // splitmix64's finaliser: neighbouring voxels spread apart
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return static_cast<std::size_t>(x);
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.empty() ? 64 : 2 * slots_.size(), 0);
    old.swap(slots_);
    size_ = 0;
    for (std::uint64_t s : old)
      if (s != 0) insert(s - 1);
  }

  std::vector<std::uint64_t> slots_;
  std::size_t size_{0};
};

}  // namespace fsg
