// libFuzzer target: the fsg-sequence manifest reader (ingest/sequence). The
// manifest comes from the input; the files it names are looked up in a folder
// that holds a real 2-frame 8x6 sequence (rgb/f0.png, depth/f0.png,
// detections/f0.json, ... as the seeds name them), so frames can be read all
// the way through. Opening and reading every frame must either work or raise
// SequenceError naming the problem: no crash, no other exception.
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/sequence_reader.h"
#include "ingest/sequence/sequence_writer.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

fsg::Frame tiny_frame(int i) {
  constexpr int w = 8, h = 6;
  fsg::Frame f;
  f.index = i;
  f.frame_id = "f" + std::to_string(i);
  f.timestamp = 0.5 * i;
  f.depth = fsg::DepthImage(w, h, 1.5f);
  f.rgb = fsg::RgbImage(w, h, fsg::Rgb{10, 20, 30});
  fsg::Detection d;
  d.id = "d0";
  d.label = "drawer";
  d.role = fsg::Role::Carrier;
  d.score = 0.9;
  d.box = Eigen::Vector4d(1, 1, 7, 5);
  d.mask = fsg::Mask{1, 1, 6, 4, std::vector<std::uint8_t>(24, 1)};
  f.detections = {d};
  return f;
}

const std::string& sequence_folder() {
  static const std::string dir = [] {
    const auto p = std::filesystem::temp_directory_path() / ("fsg-fuzz-manifest-" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    fsg::SequenceInfo info;
    info.name = "fuzz";
    info.intrinsics = {8, 6, 10.0, 10.0, 4.0, 3.0};
    info.depth_scale = 1000.0;
    fsg::SequenceWriter w(p.string(), info);
    for (int i = 0; i < 2; ++i) w.write_frame(tiny_frame(i));
    w.finish();
    std::filesystem::remove(p / "manifest.json");  // the manifest is the fuzzer's
    return p.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fsg::ReadOptions o;
  o.warn = [](const std::string&) {};
  try {
    const auto reader = fsg::open_fsg_sequence_text(sequence_folder(), text, o);
    const fsg::SequenceInfo& info = reader->info();
    if (info.intrinsics.width <= 0 || info.intrinsics.height <= 0 || !(info.depth_scale > 0) ||
        std::abs(info.up.norm() - 1.0) > 1e-9)
      std::abort();
    for (std::size_t i = 0; i < info.frame_count && i < 64; ++i) {
      (void)reader->frame_id(i);
      try {
        (void)reader->read_frame(i);
      } catch (const fsg::SequenceError&) {
      }
    }
  } catch (const fsg::SequenceError&) {
  }
  return 0;
}
