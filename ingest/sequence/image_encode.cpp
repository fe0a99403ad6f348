#include "ingest/sequence/image_encode.h"

#include "ingest/sequence/jpeg_error.h"

#include <png.h>
// jpeglib.h needs size_t and FILE declared first.
#include <cstdio>
#include <jpeglib.h>

#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <zlib.h>

namespace fsg {
namespace {

void check_shape(const RawImage& img, bool allow16) {
  if (img.width <= 0 || img.height <= 0 || !img.data)
    throw std::runtime_error("an image with no pixels (" + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + ") cannot be written");
  if ((img.channels != 1 && img.channels != 3) || (img.bit_depth != 8 && !(allow16 && img.bit_depth == 16)) ||
      (img.bit_depth == 16 && img.channels != 1))
    throw std::runtime_error("cannot write a " + std::to_string(img.bit_depth) + "-bit image with " +
                             std::to_string(img.channels) + " channel(s)");
}

// ---- PNG ----------------------------------------------------------------------

// Everything with a destructor lives here, in the caller's frame, so that a
// longjmp out of libpng never skips one.
struct PngWriter {
  png_structp png{nullptr};
  png_infop info{nullptr};
  std::vector<std::uint8_t> out;
  std::vector<png_bytep> rows;
  std::string error;
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
};

void png_encode_error(png_structp png, png_const_charp msg) {
  auto* w = static_cast<PngWriter*>(png_get_error_ptr(png));
  w->error = msg ? msg : "unknown error";
  png_longjmp(png, 1);
}
void png_encode_warning(png_structp, png_const_charp) {}  // never printed
void png_append(png_structp png, png_bytep data, png_size_t n) {
  auto* w = static_cast<PngWriter*>(png_get_io_ptr(png));
  w->out.insert(w->out.end(), data, data + n);
}
void png_flush(png_structp) {}

// Only trivially destructible locals here (see PngWriter).
bool png_encode_steps(PngWriter& w, const RawImage& img) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_set_write_fn(w.png, &w, png_append, png_flush);
  if (img.bit_depth == 16) {
    // Depth: every row filtered against the row above (Up) and zlib's
    // default strategy at level 4. On the 100 RedKitchen depth frames that
    // `fsg synth project` writes, libpng's adaptive choice (mostly Paeth) at
    // level 3 with Z_RLE took 9.35 MB and ~3.7 ms of CPU per frame to read
    // back; this takes 8.81 MB and ~2.1 ms (Paeth's unfiltering is the dear
    // part), for the same time to write; rendered depth stays within 4% of
    // its size. docs/benchmarks.md, "Ingest profile (issue 23, ingest25)".
    png_set_filter(w.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(w.png, 4);
    png_set_compression_strategy(w.png, Z_DEFAULT_STRATEGY);
  } else {
    png_set_compression_level(w.png, 3);
    png_set_compression_strategy(w.png, Z_RLE);
  }
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               img.bit_depth, img.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  if (img.bit_depth == 16) {
    const std::uint16_t one = 1;
    std::uint8_t first = 0;
    std::memcpy(&first, &one, 1);
    if (first == 1) png_set_swap(w.png);  // PNG is big-endian
  }
  png_write_image(w.png, w.rows.data());
  png_write_end(w.png, nullptr);
  return true;
}

// ---- JPEG ---------------------------------------------------------------------

void jpeg_encode_message(j_common_ptr, int) {}  // warnings and traces: never printed

struct JpegWriter {
  jpeg_compress_struct c{};
  jpeg_detail::JpegError err{};
  unsigned char* buffer{nullptr};
  unsigned long size{0};
  bool created{false};
  ~JpegWriter() {
    if (created) jpeg_destroy_compress(&c);
    std::free(buffer);  // jpeg_mem_dest's buffer
  }
};

// Only trivially destructible locals here (see JpegWriter).
bool jpeg_encode_steps(JpegWriter& w, const RawImage& img, int quality) {
  w.c.err = jpeg_std_error(&w.err.mgr);
  w.err.mgr.error_exit = jpeg_detail::error_exit;
  w.err.mgr.emit_message = jpeg_encode_message;
  if (setjmp(w.err.jump)) return false;
  jpeg_create_compress(&w.c);
  w.created = true;
  jpeg_mem_dest(&w.c, &w.buffer, &w.size);
  w.c.image_width = static_cast<JDIMENSION>(img.width);
  w.c.image_height = static_cast<JDIMENSION>(img.height);
  w.c.input_components = img.channels;
  w.c.in_color_space = img.channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&w.c);
  jpeg_set_quality(&w.c, quality, TRUE);
  jpeg_start_compress(&w.c, TRUE);
  while (w.c.next_scanline < w.c.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(img.data + img.row_bytes * w.c.next_scanline);
    jpeg_write_scanlines(&w.c, &row, 1);
  }
  jpeg_finish_compress(&w.c);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const RawImage& img) {
  check_shape(img, true);
  PngWriter w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, png_encode_error, png_encode_warning);
  if (!w.png) throw std::runtime_error("cannot start the PNG encoder (out of memory)");
  w.info = png_create_info_struct(w.png);
  if (!w.info) throw std::runtime_error("cannot start the PNG encoder (out of memory)");
  w.rows.resize(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y)
    w.rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(img.data + img.row_bytes * static_cast<std::size_t>(y));
  if (!png_encode_steps(w, img)) throw std::runtime_error("PNG encoding failed: " + w.error);
  return std::move(w.out);
}

std::vector<std::uint8_t> encode_jpeg(const RawImage& img, int quality) {
  check_shape(img, false);
  if (quality < 1 || quality > 100) throw std::runtime_error("JPEG quality " + std::to_string(quality) + " is not 1-100");
  JpegWriter w;
  if (!jpeg_encode_steps(w, img, quality)) throw std::runtime_error(std::string("JPEG encoding failed: ") + w.err.message);
  return std::vector<std::uint8_t>(w.buffer, w.buffer + w.size);
}

}  // namespace fsg
