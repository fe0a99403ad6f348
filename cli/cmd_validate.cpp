// `fsg validate SEQ`: checks a sequence folder against the input contract.
#include "cli/command.h"
#include "io/printable.h"
#include "cli/common.h"
#include "ingest/sequence/sequence_reader.h"
#include "storage/interchange/graph_json.h"

#include <filesystem>
#include <iostream>

namespace fsg::cli {

Command validate_command() {
  CommandSpec spec{"validate",
                   "SEQ [--detections DIR] [--json]",
                   "Check a sequence folder (fsg-sequence or 7-Scenes layout, or a reference front-end\n"
                   "run over its sequence): every frame's images, pose and detections, and its\n"
                   "ground-truth graph. Prints OK, or one problem per bad frame and exits 1.",
                   {{"detections", "DIR", "7-Scenes layout: folder of <frame id>.json detection files; any layout: a front-end run"},
                    {"json", "", "print {\"ok\", \"problems\": [...], ...} (exit code as without it)"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            ReadOptions o;
            o.detections_folder = a.value_or("detections", "");
            const bool json = a.has("json");
            std::unique_ptr<SequenceReader> reader;
            try {
              reader = SequenceReader::open(a.positional(0), o);
            } catch (const SequenceError& e) {
              // No folder there at all: an error like any command's (stderr, "fsg validate: "),
              // except in --json, whose reader wants one document. A folder whose manifest is
              // broken is a finding: the report on stdout.
              std::error_code ec;
              if (!json && !std::filesystem::is_directory(a.positional(0), ec)) throw;
              if (json) print_json({{"sequence", a.positional(0)}, {"ok", false}, {"problems", {e.what()}}});
              else std::cout << io::printable(e.what()) << "\n";
              return kExitFailure;
            }
            std::vector<std::string> problems = reader->validate();
            if (!reader->ground_truth_path().empty()) {
              try {  // the ground truth must be a readable fsg-graph document
                (void)read_graph_json_file(reader->ground_truth_path());
              } catch (const std::exception& e) {
                problems.push_back(std::string("ground truth: ") + e.what());
              }
            }
            const SequenceInfo& info = reader->info();
            if (json) {
              print_json({{"sequence", a.positional(0)},
                          {"ok", problems.empty()},
                          {"name", info.name},
                          {"format", info.format},
                          {"format_version", info.format_version},
                          {"frames", info.frame_count},
                          {"width", info.intrinsics.width},
                          {"height", info.intrinsics.height},
                          {"problems", problems}});
              return problems.empty() ? kExitOk : kExitFailure;
            }
            if (problems.empty()) {
              std::cout << "OK: " << info.name << " (" << info.format << " v" << info.format_version << ", "
                        << info.frame_count << " frames, " << info.intrinsics.width << "x" << info.intrinsics.height
                        << ")\n";
              return kExitOk;
            }
            for (const std::string& p : problems) std::cout << io::printable(p) << "\n";
            std::cout << problems.size() << " problem(s) in " << info.frame_count << " frames\n";
            return kExitFailure;
          }};
}

}  // namespace fsg::cli
