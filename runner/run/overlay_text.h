#pragma once
// Numbers printed on rendered frames: with the unit prefix that shows three
// significant digits (rad, mrad or urad; m, mm or um), so that an error of a
// few microradians reads as such instead of 0.000 mrad. ASCII only ("u" for
// micro): the overlay font has no other glyphs.

#include <string>

namespace testbed::runner {

/// `value` in `unit` ("rad", "m") or its milli or micro multiple, 3
/// significant digits: 0.0042 rad → "4.20 mrad", 2.3e-6 m → "2.30 um".
std::string ScaledQuantity(double value, const std::string& unit);

/// The tracking steps' overlay: "joint error …\nflange error …".
std::string TrackingStatusText(double joint_error_rad, double flange_error_m);

}  // namespace testbed::runner
