#include "planning/look_camera.h"

#include "io/number_text.h"
#include "planning/look.h"

#include <cmath>
#include <cstdlib>

namespace fsg {
namespace {

std::string number_text(double v) { return io::general(v, 10); }

bool whole_side(double v) { return std::isfinite(v) && v >= 1 && v <= kMaxLookImageSide && v == std::floor(v); }

// A number spanning all of `text`, else NaN (so the range check refuses it).
double parse_number(const std::string& text) {
  if (text.empty() || text.find_first_of(" \t\n") != std::string::npos) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() ? v : std::nan("");
}

}  // namespace

std::string look_camera_problem(const ViewPlannerSettings& s) {
  const std::string side_range = " is not a whole number in [1, " + number_text(kMaxLookImageSide) + "] pixels";
  if (!whole_side(s.image_width)) return "width " + number_text(s.image_width) + side_range;
  if (!whole_side(s.image_height)) return "height " + number_text(s.image_height) + side_range;
  if (!(std::isfinite(s.focal_px) && s.focal_px >= kMinLookFocal && s.focal_px <= kMaxLookFocal))
    return "focal length " + number_text(s.focal_px) + " is outside [" + number_text(kMinLookFocal) + ", " +
           number_text(kMaxLookFocal) + "] pixels";
  return {};
}

void set_look_camera(ViewPlannerSettings& s, const std::string& spec, const std::string& option) {
  const std::string usage = option + ": expected WxH or WxH@FOCAL in pixels (e.g. 320x240@262.5), got '" + spec + "'";
  const std::size_t x = spec.find('x');
  if (x == std::string::npos) throw LookError(usage);
  const std::size_t at = spec.find('@', x);
  ViewPlannerSettings c = s;
  c.image_width = parse_number(spec.substr(0, x));
  c.image_height = parse_number(spec.substr(x + 1, at == std::string::npos ? std::string::npos : at - x - 1));
  if (std::isnan(c.image_width) || std::isnan(c.image_height)) throw LookError(usage);
  if (at != std::string::npos) {
    c.focal_px = parse_number(spec.substr(at + 1));
    if (std::isnan(c.focal_px)) throw LookError(usage);
  } else {
    const ViewPlannerSettings defaults;
    c.focal_px = defaults.focal_px * c.image_width / defaults.image_width;
  }
  const std::string problem = look_camera_problem(c);
  if (!problem.empty()) throw LookError(option + ": " + problem + " (in '" + spec + "')");
  s.image_width = c.image_width;
  s.image_height = c.image_height;
  s.focal_px = c.focal_px;
}

std::string look_camera_text(const ViewPlannerSettings& s) {
  return number_text(s.image_width) + "x" + number_text(s.image_height) + "@" + number_text(s.focal_px);
}

}  // namespace fsg
