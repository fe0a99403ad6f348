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

std::string eta_text(std::size_t done, std::size_t total, double fps) {
  const std::size_t left = total > done ? total - done : 0;
  if (left == 0) return "0s";
  if (fps > 0 && std::isfinite(fps)) return short_duration(static_cast<double>(left) / fps);
  return "--";
}

std::string progress_status(const IngestProgress& p) {
  std::ostringstream s;
  s << "frames " << p.frames_done << "/" << p.frames_total << "  nodes " << p.nodes << "  edges " << p.edges << "  "
    << std::fixed << std::setprecision(1) << p.fps << " fps  eta " << eta_text(p.frames_done, p.frames_total, p.fps);
  return s.str();
}

std::string projection_status(std::size_t done, std::size_t total, std::size_t detections, double fps) {
  std::ostringstream s;
  s << "frames " << done << "/" << total << "  detections " << detections << "  " << std::fixed << std::setprecision(1)
    << fps << " fps  eta " << eta_text(done, total, fps);
  return s.str();
}

ProgressPrinter::ProgressPrinter() : tty_(isatty(fileno(stderr)) != 0) {}

void ProgressPrinter::operator()(const IngestProgress& p) { show(p.frames_done, p.frames_total, progress_status(p)); }

void ProgressPrinter::show(std::size_t done, std::size_t total, const std::string& s) {
  const bool last = done == total;
  if (tty_) {
    const int width = 30;
    const int filled = total ? static_cast<int>(width * std::min(done, total) / total) : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << s << "\x1b[K";
    if (last) std::cerr << "\n";
  } else if (last || done >= next_) {
    std::cerr << s << "\n";
    next_ = done + std::max<std::size_t>(1, total / 10);
  }
  std::cerr.flush();
}

}  // namespace fsg::cli
