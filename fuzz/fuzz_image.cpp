// libFuzzer target: the PNG / JPEG decoding behind colour, depth and mask
// images (ingest/sequence/image_decode, image_io). Every input must decode
// or raise std::runtime_error; a decoded image has the size it says.
#include "ingest/sequence/image_decode.h"
#include "ingest/sequence/image_io.h"

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Only our decoders: other formats are refused before any decoding.
  if (fsg::sniff_codec(bytes) == fsg::ImageCodec::Other) return 0;
  auto check = [](const auto& img) {
    if (img.width <= 0 || img.height <= 0 ||
        img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height))
      std::abort();
  };
  try {
    check(fsg::decode_rgb(bytes));
  } catch (const std::runtime_error&) {
  }
  try {
    check(fsg::decode_u16(bytes, {8, 6}));  // with an expected size, as the readers ask
  } catch (const std::runtime_error&) {
  }
  try {
    check(fsg::decode_u8(bytes));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
