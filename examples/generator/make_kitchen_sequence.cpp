// Writes examples/kitchen-sequence/: a small simulated kitchen (three
// cabinets with drawers, doors, handles and knobs; bottles with caps and a pot
// with a lid in front), 24 posed 320x240 RGB-D frames with the front end's
// detections and 2D edge scores, in the fsg-sequence layout. Deterministic:
// re-running gives the same files. Usage: make_kitchen_sequence OUT_FOLDER
#include "bench/quality/noisy_suite.h"
#include "ingest/sequence/sequence_writer.h"

#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_kitchen_sequence OUT_FOLDER\n");
    return 2;
  }
  try {
    fsg::quality::NoiseModel clean;
    clean.clean = true;
    fsg::quality::SuiteScene scene = fsg::quality::make_scene(1, 1, 24, clean);
    fsg::SequenceInfo info;
    info.name = "example-kitchen";
    info.intrinsics = fsg::quality::suite_camera();
    info.depth_scale = 1000.0;
    fsg::SequenceWriter w(argv[1], info);
    for (fsg::Frame& f : scene.frames) {
      f.timestamp = 0.2 * double(f.index);
      w.write_frame(f);
    }
    w.finish();
    std::printf("wrote %zu frames to %s\n", scene.frames.size(), argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_kitchen_sequence: %s\n", e.what());
    return 1;
  }
  return 0;
}
