// Frame overlays print errors with the prefix that keeps three significant
// digits: a tracking error of microradians must not read "0.000 mrad".

#include "runner/run/overlay_text.h"

#include <gtest/gtest.h>

namespace testbed::runner {
namespace {

TEST(OverlayTextTest, ThePrefixKeepsThreeSignificantDigits) {
  EXPECT_EQ(ScaledQuantity(2.3e-6, "rad"), "2.30 urad");
  EXPECT_EQ(ScaledQuantity(4.2e-3, "rad"), "4.20 mrad");
  EXPECT_EQ(ScaledQuantity(0.0123, "m"), "12.3 mm");
  EXPECT_EQ(ScaledQuantity(0.5, "rad"), "500 mrad");
  EXPECT_EQ(ScaledQuantity(1.5, "rad"), "1.50 rad");
  EXPECT_EQ(ScaledQuantity(-3.0e-5, "m"), "-30.0 um");
  EXPECT_EQ(ScaledQuantity(0.0, "m"), "0.00 m");
}

TEST(OverlayTextTest, TrackingStatusNamesBothErrors) {
  EXPECT_EQ(TrackingStatusText(8.5e-6, 2.0e-6), "joint error 8.50 urad\nflange error 2.00 um");
}

}  // namespace
}  // namespace testbed::runner
