// The camera `look` plans for (`fsg look --camera WxH[@FOCAL]`, Python's
// camera=): its image size and focal length set the field of view the
// targets must fit and the pixels a unit must span (docs/planning.md,
// "The camera"). One parser and one range check for the CLI, Python and the
// C++ entry point, so all three refuse the same values with the same words.
#pragma once

#include "engine/views/view_planner.h"

#include <string>

namespace fsg {

// Widths and heights up to this many pixels a side, focal lengths in
// [kMinLookFocal, kMaxLookFocal] px: beyond them no real camera, and a
// field of view under a thousandth of a degree or over 179.9 degrees.
inline constexpr double kMaxLookImageSide = 65536;
inline constexpr double kMinLookFocal = 1.0, kMaxLookFocal = 1e7;

// Empty when the settings' camera (image_width, image_height, focal_px) is
// usable, else why not, naming the value ("width 0 is not a whole number in
// [1, 65536] pixels").
std::string look_camera_problem(const ViewPlannerSettings& s);

// Sets s's camera from "WxH" or "WxH@FOCAL" (pixels). Without FOCAL the focal
// length keeps the default camera's horizontal field of view
// (525 * W / 640). Throws LookError("OPTION: ...") for a malformed or
// out-of-range value; `option` names it for the user ("--camera", "camera").
void set_look_camera(ViewPlannerSettings& s, const std::string& spec, const std::string& option);

// "320x240@262.5": the settings' camera as set_look_camera reads it.
std::string look_camera_text(const ViewPlannerSettings& s);

}  // namespace fsg
