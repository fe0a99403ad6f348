#include "ingest/sequence/image_decode.h"

#include "ingest/sequence/jpeg_error.h"

#include <png.h>
// jpeglib.h needs size_t and FILE declared first.
#include <cstdio>
#include <jpeglib.h>

#include <csetjmp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace fsg {
namespace {

std::string size_text(std::int64_t w, std::int64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// Why a header is refused ("" when fine). Checked before any pixel memory is taken.
std::string header_problem(std::int64_t w, std::int64_t h, ExpectedSize expect) {
  if (w <= 0 || h <= 0) return "has no pixels (" + size_text(w, h) + ")";
  if (expect.width > 0 && (w != expect.width || h != expect.height))
    return "is " + size_text(w, h) + ", expected " + size_text(expect.width, expect.height);
  if (w * h > kMaxImagePixels)
    return "is " + size_text(w, h) + ", more than the " + std::to_string(kMaxImagePixels) + " pixels fsg reads";
  return {};
}

// ---- PNG ----------------------------------------------------------------------

// Everything with a destructor lives here, in the caller's frame, so that a
// longjmp out of libpng never skips one.
struct PngState {
  png_structp png{nullptr};
  png_infop info{nullptr};
  std::string_view bytes;
  std::size_t pos{0};
  std::string error;     // libpng's message
  std::string refusal;   // our own (size) check
  std::vector<png_bytep> rows;
  ~PngState() { png_destroy_read_struct(&png, &info, nullptr); }
};

void png_on_error(png_structp png, png_const_charp msg) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  s->error = msg ? msg : "unknown error";
  png_longjmp(png, 1);
}
void png_on_warning(png_structp, png_const_charp) {}  // warnings are not errors; never printed

void png_read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (n > s->bytes.size() - s->pos) png_error(png, "the file ends too early (truncated)");
  std::memcpy(out, s->bytes.data() + s->pos, n);
  s->pos += n;
}

// Returns false on a libpng error (s.error) or a refused header (s.refusal).
// Only trivially destructible locals here (see PngState).
bool png_steps(PngState& s, DecodedImage& out, ExpectedSize expect) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_read_fn(s.png, &s, png_read_bytes);
  // Ancillary chunks (iCCP, zTXt, ...) may not make libpng allocate without
  // bound; none changes the pixels as decoded here (no gamma or colour
  // management), so all of them are skipped unread (num_chunks < 0: every
  // known chunk but IHDR, PLTE, tRNS, IDAT and IEND, and every unknown one).
  // A 74-byte PNG whose zTXt chunk libpng inflated took over 10 s per read
  // under AddressSanitizer (fuzz_image).
  png_set_keep_unknown_chunks(s.png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_set_chunk_malloc_max(s.png, 8u << 20);
  png_set_user_limits(s.png, 1u << 20, 1u << 20);
  png_read_info(s.png, s.info);
  png_uint_32 w = 0, h = 0;
  int depth = 0, colour = 0;
  png_get_IHDR(s.png, s.info, &w, &h, &depth, &colour, nullptr, nullptr, nullptr);
  s.refusal = header_problem(w, h, expect);
  if (!s.refusal.empty()) return false;
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
  if (depth == 16) png_set_swap(s.png);  // PNG is big-endian
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.channels = png_get_channels(s.png, s.info);
  out.bit_depth = png_get_bit_depth(s.png, s.info);
  out.row_bytes = png_get_rowbytes(s.png, s.info);
  out.data.resize(out.row_bytes * h);
  s.rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) s.rows[y] = out.data.data() + out.row_bytes * y;
  png_read_image(s.png, s.rows.data());
  png_read_end(s.png, nullptr);
  return true;
}

// ---- JPEG ---------------------------------------------------------------------

void jpeg_on_message(j_common_ptr) {}  // warnings ("Corrupt JPEG data: ...") are never printed

struct JpegState {
  jpeg_decompress_struct cinfo{};
  jpeg_detail::JpegError err{};
  bool created{false};
  std::string refusal;
  ~JpegState() {
    if (created) jpeg_destroy_decompress(&cinfo);
  }
};

bool jpeg_steps(JpegState& s, std::string_view bytes, DecodedImage& out, ExpectedSize expect) {
  s.cinfo.err = jpeg_std_error(&s.err.mgr);
  s.err.mgr.error_exit = jpeg_detail::error_exit;
  s.err.mgr.output_message = jpeg_on_message;
  if (setjmp(s.err.jump)) return false;
  jpeg_create_decompress(&s.cinfo);
  s.created = true;
  jpeg_mem_src(&s.cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&s.cinfo, TRUE);
  s.refusal = header_problem(s.cinfo.image_width, s.cinfo.image_height, expect);
  if (!s.refusal.empty()) return false;
  s.cinfo.out_color_space = s.cinfo.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&s.cinfo);
  out.width = static_cast<int>(s.cinfo.output_width);
  out.height = static_cast<int>(s.cinfo.output_height);
  out.channels = s.cinfo.output_components;
  out.bit_depth = 8;
  out.row_bytes = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.channels);
  out.data.resize(out.row_bytes * static_cast<std::size_t>(out.height));
  while (s.cinfo.output_scanline < s.cinfo.output_height) {
    JSAMPROW row = out.data.data() + out.row_bytes * s.cinfo.output_scanline;
    jpeg_read_scanlines(&s.cinfo, &row, 1);
  }
  jpeg_finish_decompress(&s.cinfo);
  return true;
}

}  // namespace

ImageCodec sniff_codec(std::string_view b) {
  static const unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), png_sig, 8) == 0) return ImageCodec::Png;
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xff && static_cast<unsigned char>(b[1]) == 0xd8 &&
      static_cast<unsigned char>(b[2]) == 0xff)
    return ImageCodec::Jpeg;
  return ImageCodec::Other;
}

DecodedImage decode_png(std::string_view bytes, ExpectedSize expect) {
  PngState s;
  s.bytes = bytes;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, png_on_error, png_on_warning);
  if (!s.png) throw std::runtime_error("cannot be decoded (libpng could not start)");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw std::runtime_error("cannot be decoded (libpng could not start)");
  DecodedImage out;
  if (!png_steps(s, out, expect)) {
    if (!s.refusal.empty()) throw std::runtime_error(s.refusal);
    throw std::runtime_error("is not a valid PNG image (" + s.error + ")");
  }
  return out;
}

int jpeg_quality(std::string_view bytes) {
  // The IJG standard luminance table (JPEG Annex K), in natural order; libjpeg
  // scales it by 5000/q (q < 50) or 200 - 2q (q >= 50) percent.
  static const int kStd[64] = {16, 11, 10, 16, 24,  40,  51,  61,  12, 12, 14, 19, 26,  58,  60,  55,
                               14, 13, 16, 24, 40,  57,  69,  56,  14, 17, 22, 29, 51,  87,  80,  62,
                               18, 22, 37, 56, 68,  109, 103, 77,  24, 35, 55, 64, 81,  104, 113, 92,
                               49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99};
  JpegState s;
  s.cinfo.err = jpeg_std_error(&s.err.mgr);
  s.err.mgr.error_exit = jpeg_detail::error_exit;
  s.err.mgr.output_message = jpeg_on_message;
  if (setjmp(s.err.jump)) return 0;
  jpeg_create_decompress(&s.cinfo);
  s.created = true;
  jpeg_mem_src(&s.cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&s.cinfo, TRUE);
  const JQUANT_TBL* t = s.cinfo.quant_tbl_ptrs[0];
  if (!t) return 0;
  double got = 0, standard = 0;
  for (int k = 0; k < 64; ++k) got += t->quantval[k], standard += kStd[k];  // sums: the order does not matter
  const double scale = 100.0 * got / standard;
  const int q = static_cast<int>(std::lround(scale <= 100.0 ? (200.0 - scale) / 2.0 : 5000.0 / scale));
  return std::clamp(q, 1, 100);
}

DecodedImage decode_jpeg(std::string_view bytes, ExpectedSize expect) {
  JpegState s;
  DecodedImage out;
  if (!jpeg_steps(s, bytes, out, expect)) {
    if (!s.refusal.empty()) throw std::runtime_error(s.refusal);
    throw std::runtime_error(std::string("is not a valid JPEG image (") + s.err.message + ")");
  }
  return out;
}

}  // namespace fsg
