// `fsg synth OUT --scene KIND --seed N ...`: a simulated sequence with ground truth.
// `fsg synth project SEQ --annotations BOXES.json --out OUT`: detections for a real
// 7-Scenes sequence from 3D box annotations.
#include "cli/command.h"
#include "cli/output_file.h"
#include "cli/progress.h"
#include "ingest/sim/project.h"
#include "ingest/sim/synth.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace fsg::cli {
namespace {

// The front-end profile: realistic (the default) or v1 (the model of issue 4).
std::string profile_of(const Args& a) { return a.value_or("profile", "realistic"); }

sim::DetectorSettings detector_settings(const Args& a) {
  const std::string noise = a.value_or("noise", "default");
  sim::DetectorSettings s;
  try {
    s = sim::DetectorSettings::profile(profile_of(a));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("fsg synth: --profile: ") + e.what());
  }
  if (noise == "clean") s = sim::DetectorSettings::clean();
  else if (noise != "default") throw UsageError("fsg synth: --noise must be default or clean, not '" + noise + "'");
  if (auto set = a.value("set")) {
    std::stringstream ss(*set);
    std::string item;
    while (std::getline(ss, item, ',')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw UsageError("fsg synth: --set wants NAME=VALUE[,NAME=VALUE...], got '" + item + "'");
      char* end = nullptr;
      const std::string value = item.substr(eq + 1);
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0') throw UsageError("fsg synth: --set " + item + ": not a number");
      try {
        s.set(item.substr(0, eq), v);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("fsg synth: ") + e.what());
      }
    }
  }
  return s;
}

long long bounded(const Args& a, const char* name, long long fallback, long long lo, long long hi) {
  const long long v = a.int_or(name, fallback);
  if (v < lo || v > hi)
    throw UsageError("fsg synth: --" + std::string(name) + " must be between " + std::to_string(lo) + " and " +
                     std::to_string(hi));
  return v;
}

int run_project(const Args& a) {
  if (a.positionals().size() != 2) throw UsageError("fsg synth project: expects SEQ (a 7-Scenes folder)");
  const auto ann = a.value("annotations");
  const auto out = a.value("out");
  if (!ann || !out) throw UsageError("fsg synth project: --annotations FILE and --out DIR are required");
  sim::ProjectOptions o;
  o.detector = detector_settings(a);
  o.seed = static_cast<std::uint64_t>(bounded(a, "seed", 1, 0, (1LL << 62)));
  o.every = static_cast<int>(bounded(a, "every", 1, 1, 1000));
  o.overlay_frame = a.value_or("overlay-frame", "");
  o.overlay_path = a.value_or("overlay", "");
  if (o.overlay_path.empty() != o.overlay_frame.empty())
    throw UsageError("fsg synth project: --overlay PNG and --overlay-frame ID go together");
  if (!o.overlay_path.empty()) {
    // The overlay must not replace a file the projection reads.
    std::vector<std::string> inputs{*ann};
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(a.positional(1), ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
      inputs.push_back(it->path().string());
    refuse_output_over_input(o.overlay_path, inputs);
  }
  // Progress as `fsg ingest` shows it (a run over 1000 frames takes a while).
  ProgressPrinter printer;
  const auto t0 = std::chrono::steady_clock::now();
  if (!a.has("quiet"))
    o.progress = [&](std::size_t done, std::size_t total, std::size_t detections) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      printer.show(done, total, projection_status(done, total, detections, s > 0 ? static_cast<double>(done) / s : 0.0));
    };
  const auto r = sim::project_annotations(a.positional(1), *ann, *out, o);
  std::cout << "projected " << r.boxes << " annotated boxes into " << r.frames << " frames: " << r.detections
            << " detections -> " << *out << "\n";
  return kExitOk;
}

Eigen::Vector3d point_option(const Args& a, const char* name) {
  const auto text = a.value(name);
  if (!text) throw UsageError(std::string("fsg synth view: --") + name + " X,Y,Z is required");
  Eigen::Vector3d p;
  const char* c = text->c_str();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    p[k] = std::strtod(c, &end);
    const char want = k < 2 ? ',' : '\0';
    if (end == c || *end != want || !std::isfinite(p[k]))
      throw UsageError(std::string("fsg synth view: --") + name + " wants X,Y,Z in metres, got '" + *text + "'");
    c = end + (k < 2 ? 1 : 0);
  }
  return p;
}

// `fsg synth view SEQ --from X,Y,Z --at X,Y,Z [--frames N] [--sweep DEG]`:
// frames from that pose appended to a synthetic sequence (docs/planning.md).
int run_view(const Args& a) {
  if (a.positionals().size() != 2) throw UsageError("fsg synth view: expects SEQ (a folder fsg synth wrote)");
  const sim::CameraView view{point_option(a, "from"), point_option(a, "at")};
  const int frames = static_cast<int>(bounded(a, "frames", 1, 1, 1000));
  const double degrees = a.double_or("sweep", 20.0);
  if (!(degrees >= 0 && degrees <= 180)) throw UsageError("fsg synth view: --sweep must be between 0 and 180 degrees");
  const auto r = sim::render_views(a.positional(1), sim::sweep(view, frames, degrees),
                                   static_cast<int>(bounded(a, "threads", 1, 1, 64)));
  std::cout << "rendered " << r.frames << " frame(s) into " << a.positional(1) << ": " << r.detections << " detections\n";
  return kExitOk;
}

}  // namespace

Command synth_command() {
  CommandSpec spec{"synth",
                   "OUT [--scene KIND | --from-graph FILE] [--seed N] [--frames F] [--width W --height H] [--profile P] [--noise clean] [--set K=V,...]\n"
                   "       fsg synth project SEQ --annotations BOXES.json --out OUT [--overlay PNG --overlay-frame ID] [--quiet]\n"
                   "       fsg synth view SEQ --from X,Y,Z --at X,Y,Z [--frames N] [--sweep DEG]",
                   "Render a procedural indoor scene (kitchen, bedroom, tabletop) into an fsg-sequence\n"
                   "folder with simulated detections and the ground-truth graph gt.json; or, with\n"
                   "`project`, make detections for a real 7-Scenes sequence from 3D box annotations;\n"
                   "or, with `view`, append frames from a camera pose to a synthetic sequence.\n"
                   "Noise model knobs: docs/simulator.md.",
                   {{"scene", "KIND", "kitchen (default), bedroom or tabletop"},
                    {"from-graph", "FILE", "render a real layout: a SceneFun3D scene or fsg-graph file (docs/simulator.md)"},
                    {"seed", "N", "random seed (same seed: byte-identical output); default 1"},
                    {"frames", "F", "number of frames; default 30"},
                    {"width", "W", "image width; default 320"},
                    {"height", "H", "image height; default 240"},
                    {"profile", "P", "front-end model: realistic (default) or v1 (issue 4's)"},
                    {"noise", "MODE", "default or clean (perfect detections and depth)"},
                    {"set", "K=V,...", "override noise-model knobs"},
                    {"threads", "T", "rendering threads; default 1"},
                    {"annotations", "FILE", "project: 3D box annotations (docs/simulator.md); required with project"},
                    {"out", "DIR", "project: output fsg-sequence folder; required with project"},
                    {"every", "K", "project: use every K-th frame; default 1"},
                    {"overlay", "PNG", "write a detection overlay (masks, boxes) of one frame"},
                    {"overlay-frame", "ID", "the frame id of the overlay (e.g. 000003)"},
                    {"quiet", "", "project: no progress output"},
                    {"from", "X,Y,Z", "view: camera position (scene frame, metres); required with view"},
                    {"at", "X,Y,Z", "view: the point looked at; required with view"},
                    {"sweep", "DEG", "view: with --frames N > 1, an arc of DEG degrees around --at; default 20"}},
                   1,
                   2};
  return {spec, [](const Args& a) {
            if (a.positional(0) == "project") return run_project(a);
            if (a.positional(0) == "view") return run_view(a);
            if (a.positionals().size() != 1) throw UsageError("fsg synth: expects one output folder");
            sim::SynthOptions o;
            o.kind = a.value_or("scene", "kitchen");
            o.seed = static_cast<std::uint64_t>(bounded(a, "seed", 1, 0, (1LL << 62)));
            o.frames = static_cast<int>(bounded(a, "frames", 30, 1, 100000));
            o.width = static_cast<int>(bounded(a, "width", 320, 16, 8192));
            o.height = static_cast<int>(bounded(a, "height", 240, 16, 8192));
            o.threads = static_cast<int>(bounded(a, "threads", 1, 1, 64));
            o.detector = detector_settings(a);
            o.profile = a.value_or("noise", "default") == "clean" ? "clean" : profile_of(a);
            o.depth.enabled = a.value_or("noise", "default") != "clean";
            o.overlay_frame = a.value_or("overlay-frame", "");
            o.overlay_path = a.value_or("overlay", "");
            if (o.overlay_path.empty() != o.overlay_frame.empty())
              throw UsageError("fsg synth: --overlay PNG and --overlay-frame ID go together");
            o.from_graph = a.value_or("from-graph", "");
            if (!o.from_graph.empty() && a.value("scene")) throw UsageError("fsg synth: --scene and --from-graph exclude each other");
            bool known = false;
            for (const auto& k : {"kitchen", "bedroom", "tabletop"}) known |= o.kind == k;
            if (!known) throw UsageError("fsg synth: unknown --scene '" + o.kind + "' (expected kitchen, bedroom or tabletop)");
            const auto r = sim::synthesize(a.positional(0), o);
            std::cout << "synthesized " << (o.from_graph.empty() ? o.kind : o.from_graph) << " seed " << o.seed << ": " << r.frames << " frames, " << r.instances
                      << " ground-truth nodes, " << r.detections << " detections -> " << a.positional(0) << "\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
