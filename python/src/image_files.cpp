// fsg.read_rgb / fsg.read_depth: image files through the sequence readers'
// codecs (ingest/sequence/image_io.h), for feeding recorded frames.
#include "python/src/errors.h"

#include "ingest/sequence/image_io.h"

#include <pybind11/numpy.h>

#include <cstring>

namespace fsg::py {
namespace {

namespace pyb = pybind11;

template <class Read>
auto read_or_input_error(const std::string& path, Read read) {
  pyb::gil_scoped_release unlocked;
  try {
    return read(path);
  } catch (const std::runtime_error& e) {
    throw InputError("\"" + path + "\" " + e.what());  // as the readers name an image
  }
}

}  // namespace

void register_images(pyb::module_& m) {
  m.def(
      "read_rgb",
      [](const std::string& path) {
        const RgbImage img = read_or_input_error(path, [](const std::string& p) { return read_rgb_file(p); });
        pyb::array_t<std::uint8_t> a({pyb::ssize_t{img.height}, pyb::ssize_t{img.width}, pyb::ssize_t{3}});
        std::memcpy(a.mutable_data(), img.pixels.data(), img.pixels.size() * 3);
        return a;
      },
      pyb::arg("path"),
      "Reads an 8-bit colour (or grey) image file as H x W x 3 uint8 RGB, as the sequence readers do. "
      "Raises InputError naming the file.");
  m.def(
      "read_depth",
      [](const std::string& path) {
        const Image<std::uint16_t> img =
            read_or_input_error(path, [](const std::string& p) { return read_u16_file(p); });
        pyb::array_t<std::uint16_t> a({pyb::ssize_t{img.height}, pyb::ssize_t{img.width}});
        std::memcpy(a.mutable_data(), img.pixels.data(), img.pixels.size() * sizeof(std::uint16_t));
        return a;
      },
      pyb::arg("path"),
      "Reads a 16-bit single-channel depth image file as H x W uint16 raw units (the sequence's "
      "depth_scale per metre, 0 = no reading). Raises InputError naming the file.");
}

}  // namespace fsg::py
