// `fsg ingest`'s and `fsg synth project`'s progress: a bar redrawn in place on a terminal, a line every
// tenth of the run otherwise; both with the estimated time left.
#pragma once

#include "ingest/pipeline/ingest_run.h"

#include <cstddef>
#include <string>

namespace fsg::cli {

// "frames 10/40  nodes 12  edges 8  5.0 fps  eta 6s" (eta --: no rate yet).
std::string progress_status(const IngestProgress& p);
// `fsg synth project`'s: "frames 10/40  detections 85  5.0 fps  eta 6s".
std::string projection_status(std::size_t done, std::size_t total, std::size_t detections, double fps);
// "6s" for the frames left at `fps` ("0s" when done, "--" without a rate).
std::string eta_text(std::size_t done, std::size_t total, double fps);
// Seconds as "45s", "2m05s", "1h02m" (rounded up to the shown unit).
std::string short_duration(double seconds);

// On a terminal (stderr) a bar redrawn in place; otherwise a line every tenth of the run.
class ProgressPrinter {
 public:
  ProgressPrinter();
  void operator()(const IngestProgress& p);
  // Any run over frames: `status` describes it (e.g. projection_status()).
  void show(std::size_t done, std::size_t total, const std::string& status);

 private:
  bool tty_;
  std::size_t next_{0};
};

}  // namespace fsg::cli
