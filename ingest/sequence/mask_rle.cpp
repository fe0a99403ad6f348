#include "ingest/sequence/mask_rle.h"

#include <algorithm>
#include <stdexcept>

namespace fsg {

CocoRle encode_rle(const Mask& mask, int image_width, int image_height) {
  CocoRle rle{image_height, image_width, {}};
  std::uint8_t current = 0;
  std::uint32_t run = 0;
  // Column-major, as COCO: down each column, columns left to right.
  for (int x = 0; x < image_width; ++x) {
    for (int y = 0; y < image_height; ++y) {
      const std::uint8_t v = mask.contains(x, y) ? 1 : 0;
      if (v != current) {
        rle.counts.push_back(run);
        run = 0;
        current = v;
      }
      ++run;
    }
  }
  rle.counts.push_back(run);
  return rle;
}

namespace {

// Calls f(x, y0, y1) for every run of set pixels of the full-image mask,
// cut at the columns' ends: the pixels (x, y0) .. (x, y1 - 1). One call per
// piece of a run instead of one per pixel (a division and a modulo each).
template <class F>
void for_each_column_run(const CocoRle& rle, F f) {
  const std::uint64_t total = static_cast<std::uint64_t>(rle.width) * rle.height;
  std::uint64_t sum = 0;
  for (auto c : rle.counts) sum += c;
  if (sum != total)
    throw std::invalid_argument("RLE counts sum to " + std::to_string(sum) + ", expected height * width = " +
                                std::to_string(total));
  if (total == 0) return;
  const std::uint64_t h = static_cast<std::uint64_t>(rle.height);
  std::uint64_t pos = 0;
  for (std::size_t i = 0; i < rle.counts.size(); ++i) {
    const std::uint64_t end = pos + rle.counts[i];
    if (i % 2 == 1) {
      for (std::uint64_t p = pos; p < end;) {
        const std::uint64_t y = p % h, n = std::min(end - p, h - y);
        f(static_cast<int>(p / h), static_cast<int>(y), static_cast<int>(y + n));
        p += n;
      }
    }
    pos = end;
  }
}

}  // namespace

Mask decode_rle(const CocoRle& rle, int x0, int y0, int w, int h) {
  Mask m;
  m.x0 = std::max(0, x0);
  m.y0 = std::max(0, y0);
  m.width = std::max(0, std::min(x0 + w, rle.width) - m.x0);
  m.height = std::max(0, std::min(y0 + h, rle.height) - m.y0);
  m.bits.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  for_each_column_run(rle, [&](int x, int ya, int yb) {
    if (x < m.x0 || x >= m.x0 + m.width) return;
    for (int y = std::max(ya, m.y0); y < std::min(yb, m.y0 + m.height); ++y)
      m.bits[static_cast<std::size_t>(y - m.y0) * m.width + (x - m.x0)] = 1;
  });
  return m;
}

std::size_t rle_pixels_outside(const CocoRle& rle, int x0, int y0, int w, int h) {
  std::size_t n = 0;
  for_each_column_run(rle, [&](int x, int ya, int yb) {
    const bool column_inside = x >= x0 && x < x0 + w;
    const int inside = column_inside ? std::max(0, std::min(yb, y0 + h) - std::max(ya, y0)) : 0;
    n += static_cast<std::size_t>(yb - ya - inside);
  });
  return n;
}

std::string compress_counts(const std::vector<std::uint32_t>& counts) {
  std::string s;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= counts[i - 2];  // COCO stores differences after the third count
    bool more = true;
    while (more) {
      long long c = x & 0x1f;
      x >>= 5;  // arithmetic shift keeps the sign, as in pycocotools
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

std::vector<std::uint32_t> decompress_counts(const std::string& s) {
  std::vector<std::uint32_t> counts;
  std::size_t p = 0;
  while (p < s.size()) {
    // 5 bits per character, the last one's 0x10 the sign. Runs are 32-bit
    // and stored as differences, so 7 characters (35 bits) hold any of them;
    // more would shift past 64 bits (undefined behaviour the fuzzer found).
    constexpr int kMaxChars = 7;
    std::uint64_t bits = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= s.size()) throw std::invalid_argument("compressed RLE ends inside a number");
      const int c = static_cast<unsigned char>(s[p]) - 48;
      if (c < 0 || c > 63) throw std::invalid_argument("compressed RLE has an invalid character at " + std::to_string(p));
      if (k == kMaxChars) throw std::invalid_argument("compressed RLE number too long at " + std::to_string(p));
      bits |= static_cast<std::uint64_t>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10)) bits |= ~std::uint64_t(0) << (5 * k);  // sign-extend
    }
    long long x = static_cast<long long>(bits);
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0 || x > 0xffffffffLL) throw std::invalid_argument("compressed RLE decodes to a negative run");
    counts.push_back(static_cast<std::uint32_t>(x));
  }
  return counts;
}

}  // namespace fsg
