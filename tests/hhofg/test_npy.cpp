// The strict .npy / .npz reader (io/npy.h): what numpy writes reads back, and
// every malformed header, dtype, size or archive is refused naming the file,
// the array and the field.
#include "io/npy.h"
#include "tests/test_support.h"

#include <zip.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace fsg::io {
namespace {

// A .npy document as numpy.save writes it (version 1: 2-byte header length,
// header padded with spaces to a multiple of 64 and ended by a newline).
std::string npy(const std::string& dict, const std::string& data, int version = 1) {
  const std::size_t pre = version == 1 ? 10 : 12;
  std::string header = dict;
  while ((pre + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string out("\x93NUMPY", 6);
  out += static_cast<char>(version);
  out += '\0';
  const std::size_t n = header.size();
  out += static_cast<char>(n & 0xff);
  out += static_cast<char>((n >> 8) & 0xff);
  if (version > 1) out += std::string(2, '\0');
  return out + header + data;
}

template <class T>
std::string bytes_of(std::initializer_list<T> v) {
  std::string s(v.size() * sizeof(T), '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Writes an archive of (name, bytes) members with libzip; `deflate` picks the method.
std::string write_zip(const test::TempDir& dir, const std::vector<std::pair<std::string, std::string>>& members,
                      bool deflate) {
  const std::string path = dir.path(deflate ? "a-deflate.npz" : "a-stored.npz");
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  EXPECT_NE(z, nullptr);
  for (const auto& [name, data] : members) {
    zip_source_t* s = zip_source_buffer(z, data.data(), data.size(), 0);
    const zip_int64_t i = zip_file_add(z, name.c_str(), s, ZIP_FL_OVERWRITE);
    EXPECT_GE(i, 0);
    zip_set_file_compression(z, static_cast<zip_uint64_t>(i), deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  EXPECT_EQ(zip_close(z), 0);
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Npy, ReadsFloat32MatrixInCOrder) {
  const NpyArray a = parse_npy(npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }",
                                   bytes_of<float>({1, 2, 3, 4, 5, 6.5f})),
                               "f.npz: boxes");
  EXPECT_EQ(a.dtype(), NpyDtype::Float32);
  ASSERT_EQ(a.shape(), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(a.count(), 6u);
  EXPECT_EQ(a.number(5), 6.5);
  EXPECT_EQ(a.number(3), 4.0);
  a.expect_shape({-1, 3});
  a.expect_dtype({NpyDtype::Float32});
}

TEST(Npy, FortranOrderIsTransposedToCOrder) {
  // [[1, 2, 3], [4, 5, 6]] stored column by column: 1 4 2 5 3 6.
  const NpyArray a = parse_npy(npy("{'descr': '<i8', 'fortran_order': True, 'shape': (2, 3), }",
                                   bytes_of<std::int64_t>({1, 4, 2, 5, 3, 6})),
                               "f: a");
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(a.integer(i), static_cast<std::int64_t>(i + 1)) << i;
}

TEST(Npy, Versions2And3AndOneByteTypes) {
  const NpyArray b = parse_npy(npy("{'descr': '|b1', 'fortran_order': False, 'shape': (3,), }",
                                   std::string("\x01\x00\x01", 3), 2),
                               "f: masks");
  EXPECT_EQ(b.dtype(), NpyDtype::Bool);
  EXPECT_TRUE(b.flag(0));
  EXPECT_FALSE(b.flag(1));
  const NpyArray e = parse_npy(npy("{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }", "", 3), "f: e");
  EXPECT_EQ(e.count(), 0u);
  // A zero dimension empties the array however large the others are.
  const NpyArray z = parse_npy(npy("{'descr': '<f8', 'fortran_order': False, 'shape': (100000000000, 0), }", "", 3),
                               "f: z");
  EXPECT_EQ(z.count(), 0u);
  const NpyArray s = parse_npy(npy("{'descr': '<i4', 'fortran_order': False, 'shape': (), }", bytes_of<int>({-7})),
                               "f: scalar");
  EXPECT_EQ(s.count(), 1u);
  EXPECT_EQ(s.integer(0), -7);
}

TEST(Npy, RefusalsNameFileArrayAndField) {
  const auto bad = [](const std::string& dict, const std::string& data) {
    return message_of([&] { (void)parse_npy(npy(dict, data), "m.npz: points_world"); });
  };
  EXPECT_EQ(bad("{'descr': '>f4', 'fortran_order': False, 'shape': (1,), }", std::string(4, '\0')),
            "m.npz: points_world: descr: dtype '>f4' is not supported (expected little-endian bool, uint8, int32, "
            "int64, float32 or float64)");
  EXPECT_EQ(bad("{'descr': '|O', 'fortran_order': False, 'shape': (1,), }", std::string(8, '\0')),
            "m.npz: points_world: descr: dtype '|O' is not supported (expected little-endian bool, uint8, int32, "
            "int64, float32 or float64)");
  EXPECT_EQ(bad("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", std::string(20, '\0')),
            "m.npz: points_world: data: shape (2, 3) of float32 needs 24 bytes, the array has 20");
  EXPECT_EQ(bad("{'descr': '<f4', 'shape': (1,), }", std::string(4, '\0')),
            "m.npz: points_world: fortran_order: missing from the header");
  EXPECT_NE(bad("{'descr': '<f4', 'fortran_order': False, 'shape': (1,), 'x': 1}", "").find("unexpected or repeated "
                                                                                            "key 'x'"),
            std::string::npos);
  EXPECT_EQ(bad("{'descr': '|b1', 'fortran_order': False, 'shape': (1,), }", "\x02"),
            "m.npz: points_world: data: a bool element is 2 (expected 0 or 1)");
  // A shape whose byte size passes the limit is refused before anything is allocated.
  EXPECT_NE(bad("{'descr': '<f8', 'fortran_order': False, 'shape': (100000, 100000, 100000), }", "")
                .find("shape: (100000, 100000, 100000) of float64 is over the limit of 1073741824 bytes"),
            std::string::npos);
  EXPECT_NE(bad("{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999999999999,), }", "")
                .find("dimension is too large"),
            std::string::npos);
  EXPECT_EQ(message_of([] { (void)parse_npy("PK\x03\x04 not npy", "m.npz: a"); }),
            "m.npz: a: magic: not a .npy array (it does not start with \\x93NUMPY)");
  std::string v4 = npy("{'descr': '<f4', 'fortran_order': False, 'shape': (0,), }", "");
  v4[6] = 4;
  EXPECT_EQ(message_of([&] { (void)parse_npy(v4, "m.npz: a"); }),
            "m.npz: a: version: .npy format version 4.0 (expected 1.0, 2.0 or 3.0)");
  const std::string cut = npy("{'descr': '<f4', 'fortran_order': False, 'shape': (0,), }", "").substr(0, 30);
  EXPECT_NE(message_of([&] { (void)parse_npy(cut, "m.npz: a"); }).find("m.npz: a: header: truncated"),
            std::string::npos);
}

TEST(Npy, TypedExpectationsNameTheField) {
  const NpyArray a = parse_npy(npy("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }",
                                   bytes_of<double>({0, 1, 2, 3})),
                               "map_nodes.npz: point_offsets");
  EXPECT_EQ(message_of([&] { a.expect_dtype({NpyDtype::Int64}); }),
            "map_nodes.npz: point_offsets: descr: dtype is float64, expected int64");
  EXPECT_EQ(message_of([&] { a.expect_shape({-1, 3}); }),
            "map_nodes.npz: point_offsets: shape: (4,) has 1 dimension, expected 2");
  EXPECT_EQ(message_of([&] { a.expect_shape({5}); }),
            "map_nodes.npz: point_offsets: shape: (4,): dimension 0 is 4, expected 5");
}

TEST(Npz, StoredAndDeflatedArchivesRead) {
  test::TempDir dir;
  const std::string boxes = npy("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 4), }",
                                bytes_of<float>({1, 2, 3, 4}));
  const std::string ids = npy("{'descr': '<i8', 'fortran_order': False, 'shape': (2,), }",
                              bytes_of<std::int64_t>({0, 9}));
  for (bool deflate : {false, true}) {
    const std::string path = write_zip(dir, {{"boxes.npy", boxes}, {"point_offsets.npy", ids}}, deflate);
    const NpzArchive z = NpzArchive::open_file(path);
    EXPECT_EQ(z.names(), (std::vector<std::string>{"boxes", "point_offsets"}));
    EXPECT_TRUE(z.has("boxes"));
    EXPECT_EQ(z.read("boxes").number(3), 4.0);
    EXPECT_EQ(z.read("point_offsets").integer(1), 9);
    EXPECT_EQ(z.read("boxes").where(), path + ": boxes");
    EXPECT_EQ(message_of([&] { (void)z.read("masks"); }),
              path + ": masks: missing array (the archive has: boxes, point_offsets)");
  }
}

TEST(Npz, TruncatedCorruptAndForeignArchivesAreRefused) {
  test::TempDir dir;
  const std::string big = npy("{'descr': '<f4', 'fortran_order': False, 'shape': (256,), }",
                              std::string(1024, '\x01'));
  const std::string full = slurp(write_zip(dir, {{"points_world.npy", big}}, true));
  // Truncated: the central directory is gone.
  EXPECT_NE(message_of([&] { (void)NpzArchive::from_bytes(full.substr(0, full.size() / 2), "t.npz"); })
                .find("t.npz: zip: not a readable zip archive"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { (void)NpzArchive::from_bytes("", "e.npz"); }),
            "e.npz: zip: not a zip archive (0 bytes, shorter than a zip's end record)");
  // A flipped byte inside the deflated data: the checksum (or inflate) catches it.
  std::string bent = full;
  bent[60] = static_cast<char>(bent[60] ^ 0x55);
  EXPECT_NE(message_of([&] {
              const NpzArchive z = NpzArchive::from_bytes(bent, "c.npz");
              (void)z.read("points_world");
            }).find("c.npz: points_world: "),
            std::string::npos);
  // Members that are not NAME.npy.
  const std::string other = slurp(write_zip(dir, {{"readme.txt", "hello"}}, false));
  EXPECT_EQ(message_of([&] { (void)NpzArchive::from_bytes(other, "o.npz"); }),
            "o.npz: readme.txt: not a .npy member (an .npz holds only NAME.npy entries)");
  // The per-archive budget.
  NpyLimits tight;
  tight.max_total_bytes = 512;
  EXPECT_NE(message_of([&] { (void)NpzArchive::from_bytes(full, "l.npz", tight).read("points_world"); })
                .find("l.npz: points_world: zip: reading it would pass the limit of 512 bytes per archive"),
            std::string::npos);
}

}  // namespace
}  // namespace fsg::io
