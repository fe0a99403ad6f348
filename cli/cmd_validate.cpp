// `fsg validate SEQ`: checks a sequence folder against the input contract.
#include "cli/command.h"
#include "ingest/sequence/sequence_reader.h"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace fsg::cli {

Command validate_command() {
  CommandSpec spec{"validate",
                   "SEQ [--detections DIR]",
                   "Check a sequence folder (fsg-sequence or 7-Scenes layout): every frame's images,\n"
                   "pose and detections. Prints OK, or one problem per bad frame and exits 1.",
                   {{"detections", "DIR", "7-Scenes layout: folder of <frame id>.json detection files"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            ReadOptions o;
            o.detections_folder = a.value_or("detections", "");
            std::unique_ptr<SequenceReader> reader;
            try {
              reader = SequenceReader::open(a.positional(0), o);
            } catch (const SequenceError& e) {
              std::cout << e.what() << "\n";
              return kExitFailure;
            }
            std::vector<std::string> problems = reader->validate();
            if (!reader->ground_truth_path().empty()) {
              std::ifstream gt(reader->ground_truth_path());
              if (!gt) problems.push_back(reader->ground_truth_path() + ": ground truth: cannot be read");
            }
            const SequenceInfo& info = reader->info();
            if (problems.empty()) {
              std::cout << "OK: " << info.name << " (" << info.format << " v" << info.format_version << ", "
                        << info.frame_count << " frames, " << info.intrinsics.width << "x" << info.intrinsics.height
                        << ")\n";
              return kExitOk;
            }
            for (const std::string& p : problems) std::cout << p << "\n";
            std::cout << problems.size() << " problem(s) in " << info.frame_count << " frames\n";
            return kExitFailure;
          }};
}

}  // namespace fsg::cli
