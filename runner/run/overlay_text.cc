#include "runner/run/overlay_text.h"

#include <cmath>
#include <cstdio>

namespace testbed::runner {

std::string ScaledQuantity(double value, const std::string& unit) {
  const double magnitude = std::abs(value);
  double scale = 1.0;
  const char* prefix = "";
  if (magnitude < 1e-3 && magnitude > 0.0) {
    scale = 1e6;
    prefix = "u";
  } else if (magnitude < 1.0 && magnitude > 0.0) {
    scale = 1e3;
    prefix = "m";
  }
  const double shown = value * scale;
  // Three significant digits: 4.20, 12.3, 123.
  const int decimals = std::abs(shown) >= 100.0 ? 0 : std::abs(shown) >= 10.0 ? 1 : 2;
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f %s%s", decimals, shown, prefix, unit.c_str());
  return text;
}

std::string TrackingStatusText(double joint_error_rad, double flange_error_m) {
  return "joint error " + ScaledQuantity(joint_error_rad, "rad") + "\nflange error " +
         ScaledQuantity(flange_error_m, "m");
}

}  // namespace testbed::runner
