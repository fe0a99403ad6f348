// `fsg ingest`: build a scene graph from a posed RGB-D sequence with detections.
#include "cli/command.h"
#include "storage/node_counts.h"
#include "io/printable.h"
#include "cli/common.h"
#include "cli/progress.h"
#include "ingest/pipeline/ingest_run.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace fsg::cli {

Command ingest_command() {
  CommandSpec spec{"ingest",
                   "DB SEQ [--scene NAME] [--config FILE] [--stride K] [--ablation A] [--resume]",
                   "Build a functional scene graph from the sequence folder SEQ (fsg-sequence or\n"
                   "7-Scenes layout, or a reference front-end run over the sequence its\n"
                   "run_config.json names) and store it in DB (created when missing) as a new scene.\n"
                   "Commits every --batch frames; --resume continues an interrupted ingest.",
                   {{"scene", "NAME", "scene name (default: the sequence's name)"},
                    {"config", "FILE", "engine settings (JSON over the defaults; docs/ingest.md)"},
                    {"stride", "K", "use every K-th frame (default: 1)"},
                    {"ablation", "A", "assoc-openfg, no-go-count or 2d-hierarchy"},
                    {"resume", "", "continue the scene's interrupted ingest"},
                    {"batch", "N", "frames per transaction (default: 20)"},
                    {"detections", "DIR", "7-Scenes layout: folder of per-frame detection files; any layout: a front-end run"},
                    {"skip-bad-frames", "", "skip unreadable frames with a warning instead of failing"},
                    {"quiet", "", "no progress output"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            IngestRunOptions o;
            o.sequence = a.positional(1);
            o.scene = a.value_or("scene", "");
            o.config_file = a.value_or("config", "");
            const long long stride = a.int_or("stride", 1);
            if (stride < 1) throw UsageError("fsg ingest: --stride must be at least 1");
            o.stride = static_cast<std::size_t>(stride);
            const long long batch = a.int_or("batch", 20);
            if (batch < 1) throw UsageError("fsg ingest: --batch must be at least 1");
            o.batch_frames = static_cast<std::size_t>(batch);
            if (const auto ab = a.value("ablation")) {
              try {
                o.ablation = parse_ablation(*ab);
              } catch (const std::invalid_argument& e) {
                throw UsageError(std::string("fsg ingest: ") + e.what());
              }
            }
            o.resume = a.has("resume");
            o.skip_bad_frames = a.has("skip-bad-frames");
            o.detections_folder = a.value_or("detections", "");
            const std::string db = a.positional(0);
            const bool existed = std::filesystem::exists(db);
            // verify: a corrupted database is refused before anything is written to it.
            OpenOptions open;
            open.mode = OpenOptions::Mode::Create;
            open.verify = true;
            ProgressPrinter printer;
            std::function<void(const IngestProgress&)> progress;
            if (!a.has("quiet")) progress = std::ref(printer);
            IngestSummary s;
            std::optional<Store> store(Store::open(db, open));
            try {
              s = run_ingest(*store, o, progress, [](const std::string& w) { std::cerr << "warning: " << io::printable(w) << "\n"; });
            } catch (...) {
              // A database this run created and never committed to goes again:
              // a failed ingest leaves the disk as it was. (Asking must not
              // replace the error being reported.)
              bool created_empty = false;
              try {
                created_empty = !existed && store->scenes().empty();
              } catch (const std::exception&) {
              }
              if (created_empty) {
                store.reset();
                for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
              }
              throw;
            }
            // The store's counts, worded as `fsg scenes` and `fsg stats` word them.
            const NodeCounts c = node_counts(*store, s.scene_id);
            std::cout << "ingested scene '" << s.scene << "': " << c.nodes << " nodes (" << node_counts_text(c) << "), "
                      << s.edges << " edges, "
                      << s.frames_processed << " frames" << (o.resume ? " (resumed)" : "");
            if (s.frames_skipped) std::cout << ", " << s.frames_skipped << " bad frames skipped";
            std::cout << std::fixed << std::setprecision(1) << " in " << s.seconds << " s\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
