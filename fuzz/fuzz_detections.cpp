// libFuzzer target: a frame's detections file (ingest/sequence/detections_json)
// with its COCO RLE masks, list and compressed. Every input must be refused
// with SequenceError or give detections whose masks lie inside their boxes
// and survive an RLE round trip.
#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/mask_rle.h"
#include "ingest/sequence/sequence_reader.h"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace {
constexpr int kWidth = 64, kHeight = 48;  // the seeds are made for this image size
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // PNG masks resolve against a folder that holds nothing: they fail as missing.
  const fsg::DetectionsContext where{"fuzz.json", "f0", kWidth, kHeight, "/nonexistent-fsg-fuzz"};
  fsg::FrameDetections d;
  try {
    d = fsg::parse_detections_json(text, where);
  } catch (const fsg::SequenceError&) {
    return 0;
  }
  for (const fsg::Detection& det : d.detections) {
    const fsg::PixelWindow w = fsg::box_window(det.box);
    if (det.mask.area() == 0 || det.mask.x0 < w.x0 || det.mask.y0 < w.y0 ||
        det.mask.x0 + det.mask.width > w.x0 + w.width || det.mask.y0 + det.mask.height > w.y0 + w.height)
      std::abort();
    const fsg::CocoRle rle = fsg::encode_rle(det.mask, kWidth, kHeight);
    const fsg::Mask back = fsg::decode_rle(rle, det.mask.x0, det.mask.y0, det.mask.width, det.mask.height);
    if (!(back == det.mask)) std::abort();
    if (fsg::decompress_counts(fsg::compress_counts(rle.counts)) != rle.counts) std::abort();
  }
  return 0;
}
