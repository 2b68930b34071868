// The series files: header and number format (the same run gives the same
// bytes), gaps, rows that do not fit, disabled series, and the page's
// decimation that keeps peaks.

#include "runner/report/series.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "runner/report/report_page.h"

namespace testbed::runner {
namespace {

TEST(SeriesTest, CsvHasTheHeaderNineDigitsAndEmptyFieldsForGaps) {
  Series s("track_tracking", {"time_s", "q1_rad", "ee_error_mm"});
  s.Append({0.0, 0.1, 1.0 / 3.0});
  s.Append({0.001, -2.356, std::numeric_limits<double>::quiet_NaN()});
  s.Append({1e-12, 123456789012.0, 0.5});
  EXPECT_EQ(s.rows(), 3u);
  EXPECT_EQ(s.ToCsv(),
            "time_s,q1_rad,ee_error_mm\n"
            "0,0.1,0.333333333\n"
            "0.001,-2.356,\n"
            "1e-12,1.23456789e+11,0.5\n");
}

TEST(SeriesTest, ARowOfTheWrongWidthOrAnUnknownPlotColumnIsRefused) {
  Series s("x_y", {"a_s", "b_mm"});
  EXPECT_THROW(s.Append({1.0}), std::invalid_argument);
  EXPECT_THROW(s.Plot({"title", "a_s", {"c_mm"}}), std::invalid_argument);
  EXPECT_THROW(s.Column("c_mm"), std::invalid_argument);
  s.Plot({"title", "a_s", {"b_mm"}});
  EXPECT_EQ(s.plots().size(), 1u);
}

TEST(SeriesTest, ADisabledSeriesKeepsNoRowsButChecksThem) {
  Series s("x_y", {"a_s"}, /*enabled=*/false);
  s.Append({1.0});
  EXPECT_EQ(s.rows(), 0u);
  EXPECT_THROW(s.Append({1.0, 2.0}), std::invalid_argument);
}

TEST(SeriesTest, NumberedColumnsCarryTheUnit) {
  EXPECT_EQ(NumberedColumns("q", 3, "rad"),
            (std::vector<std::string>{"q1_rad", "q2_rad", "q3_rad"}));
}

TEST(DecimationTest, ShortSeriesAreKeptWhole) {
  const std::vector<double> y = {3, 1, 2};
  EXPECT_EQ(DecimatedRows(y, 2), (std::vector<size_t>{0, 1, 2}));
}

TEST(DecimationTest, EveryBucketKeepsItsExtremesInRowOrder) {
  std::vector<double> y(1000, 0.0);
  y[123] = 5.0;   // a one-sample spike
  y[777] = -4.0;  // and a dip
  const std::vector<size_t> rows = DecimatedRows(y, 10);
  EXPECT_LE(rows.size(), 20u);
  EXPECT_NE(std::find(rows.begin(), rows.end(), 123u), rows.end());
  EXPECT_NE(std::find(rows.begin(), rows.end(), 777u), rows.end());
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
}

TEST(DecimationTest, ABucketOfGapsStaysAGap) {
  std::vector<double> y(100, 1.0);
  for (size_t i = 50; i < 60; ++i) y[i] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<size_t> rows = DecimatedRows(y, 10);
  EXPECT_NE(std::find(rows.begin(), rows.end(), 50u), rows.end());
}

}  // namespace
}  // namespace testbed::runner
