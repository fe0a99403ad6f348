// `fsg ingest`'s progress: a bar redrawn in place on a terminal, a line every
// tenth of the run otherwise; both with the estimated time left.
#pragma once

#include "ingest/pipeline/ingest_run.h"

#include <cstddef>
#include <string>

namespace fsg::cli {

// "frames 10/40  nodes 12  edges 8  5.0 fps  eta 6s" (eta --: no rate yet).
std::string progress_status(const IngestProgress& p);
// Seconds as "45s", "2m05s", "1h02m" (rounded up to the shown unit).
std::string short_duration(double seconds);

class ProgressPrinter {
 public:
  ProgressPrinter();
  void operator()(const IngestProgress& p);

 private:
  bool tty_;
  std::size_t next_{0};
};

}  // namespace fsg::cli
