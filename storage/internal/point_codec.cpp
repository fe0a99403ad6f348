#include "storage/internal/point_codec.h"

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fsg::point_codec {
namespace {

constexpr std::uint8_t kMagic[4] = {'F', 'S', 'G', 'P'};
constexpr std::size_t kHeaderBytes = 12;
static_assert(sizeof(float) == 4, "float32 expected");
// Whether a point list's memory is the blob's layout already.
constexpr bool kLittleEndianPacked =
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && sizeof(Eigen::Vector3f) == 12 &&
    sizeof(std::array<std::uint8_t, 3>) == 3;

std::uint8_t* put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
  return p + 4;
}
std::uint32_t get_u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

}  // namespace

std::vector<std::uint8_t> encode(const PointCloud& cloud) {
  std::vector<std::uint8_t> out;
  encode_into(cloud, out);
  return out;
}

void encode_into(const PointCloud& cloud, std::vector<std::uint8_t>& out) {
  out.clear();
  append_to(cloud, out);
}

void append_to(const PointCloud& cloud, std::vector<std::uint8_t>& out) {
  if (!cloud.rgb.empty() && cloud.rgb.size() != cloud.xyz.size())
    throw std::invalid_argument("point cloud has " + std::to_string(cloud.xyz.size()) + " points but " +
                                std::to_string(cloud.rgb.size()) + " colours");
  if (cloud.xyz.size() > 0xffffffffu) throw std::invalid_argument("point cloud too large");
  const bool coloured = !cloud.rgb.empty();
  const std::size_t at = out.size();
  out.resize(at + kHeaderBytes + cloud.xyz.size() * (coloured ? 15 : 12));
  std::uint8_t* p = out.data() + at;
  std::memcpy(p, kMagic, 4);
  p[4] = 1;
  p[5] = coloured ? 1 : 0;
  p[6] = p[7] = 0;
  p = put_u32(p + 8, static_cast<std::uint32_t>(cloud.xyz.size()));
  // The stored layout is the in-memory one on a little-endian host (packed
  // float32 triples, packed RGB triples): one copy each, the bulk insert's
  // largest cost of its own. Elsewhere byte by byte.
  if (kLittleEndianPacked) {
    if (cloud.xyz.empty()) return;  // memcpy from an empty vector's null data is undefined
    std::memcpy(p, cloud.xyz.data(), cloud.xyz.size() * 12);
    p += cloud.xyz.size() * 12;
    if (coloured) std::memcpy(p, cloud.rgb.data(), cloud.rgb.size() * 3);
    return;
  }
  for (const Eigen::Vector3f& v : cloud.xyz)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t bits;
      std::memcpy(&bits, &v[k], 4);
      p = put_u32(p, bits);
    }
  for (const auto& c : cloud.rgb) {
    std::memcpy(p, c.data(), 3);
    p += 3;
  }
}

PointCloud decode(const std::vector<std::uint8_t>& blob) {
  if (blob.size() < kHeaderBytes || std::memcmp(blob.data(), kMagic, 4) != 0)
    throw std::runtime_error("point blob has no FSGP header");
  if (blob[4] != 1) throw std::runtime_error("point blob version " + std::to_string(blob[4]) + " is unknown");
  const bool coloured = (blob[5] & 1) != 0;
  const std::uint64_t count = get_u32(blob.data() + 8);
  const std::uint64_t expected = kHeaderBytes + count * (coloured ? 15 : 12);
  if (blob.size() != expected)
    throw std::runtime_error("point blob of " + std::to_string(blob.size()) + " bytes does not hold " +
                             std::to_string(count) + " points (" + std::to_string(expected) + " bytes)");
  PointCloud cloud;
  cloud.xyz.resize(count);
  const std::uint8_t* p = blob.data() + kHeaderBytes;
  for (std::uint64_t i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k, p += 4) {
      const std::uint32_t bits = get_u32(p);
      std::memcpy(&cloud.xyz[i][k], &bits, 4);
    }
  if (coloured) {
    cloud.rgb.resize(count);
    for (std::uint64_t i = 0; i < count; ++i, p += 3) cloud.rgb[i] = {p[0], p[1], p[2]};
  }
  return cloud;
}

}  // namespace fsg::point_codec
