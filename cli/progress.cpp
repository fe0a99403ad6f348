#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fsg::cli {

std::string short_duration(double seconds) {
  const long long s = static_cast<long long>(std::ceil(std::max(0.0, seconds)));
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%llds", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  else {
    const long long minutes = (s + 59) / 60;
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", minutes / 60, minutes % 60);
  }
  return buf;
}

std::string progress_status(const IngestProgress& p) {
  std::ostringstream s;
  s << "frames " << p.frames_done << "/" << p.frames_total << "  nodes " << p.nodes << "  edges " << p.edges << "  "
    << std::fixed << std::setprecision(1) << p.fps << " fps  eta ";
  const std::size_t left = p.frames_total > p.frames_done ? p.frames_total - p.frames_done : 0;
  if (left == 0) s << "0s";
  else if (p.fps > 0 && std::isfinite(p.fps)) s << short_duration(static_cast<double>(left) / p.fps);
  else s << "--";
  return s.str();
}

ProgressPrinter::ProgressPrinter() : tty_(isatty(fileno(stderr)) != 0) {}

void ProgressPrinter::operator()(const IngestProgress& p) {
  const bool last = p.frames_done == p.frames_total;
  const std::string s = progress_status(p);
  if (tty_) {
    const int width = 30;
    const int filled = p.frames_total ? static_cast<int>(width * p.frames_done / p.frames_total) : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << s << "\x1b[K";
    if (last) std::cerr << "\n";
  } else if (last || p.frames_done >= next_) {
    std::cerr << s << "\n";
    next_ = p.frames_done + std::max<std::size_t>(1, p.frames_total / 10);
  }
  std::cerr.flush();
}

}  // namespace fsg::cli
