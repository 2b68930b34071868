// The ToF readings file (control/tof_readings.h): what follow_head writes
// reads back to the same samples and bytes; malformed files are refused with
// their file and line.

#include "control/tof_readings.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace testbed::control {
namespace {

TEST(TofReadingsTest, WrittenSamplesReadBackExactly) {
  std::vector<TofReadingRow> rows(3);
  rows[0] = {0.012000000000000004, 0, {0.038, TofSample::Status::kOk, 0.0}};
  rows[1] = {0.016, 6, {0.0, TofSample::Status::kNoTarget, 0.0149}};
  rows[2] = {1.0 / 3.0, 3, {0.0, TofSample::Status::kDisconnected, 0.3}};
  const std::string text = FormatTofReadings(rows);
  const std::vector<TofReadingRow> back = ParseTofReadings(text, "t.csv", 7);
  ASSERT_EQ(back.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].received_s, rows[i].received_s);
    EXPECT_EQ(back[i].sensor, rows[i].sensor);
    EXPECT_EQ(back[i].sample.stamp_s, rows[i].sample.stamp_s);
    EXPECT_EQ(back[i].sample.range_m, rows[i].sample.range_m);
    EXPECT_EQ(back[i].sample.status, rows[i].sample.status);
  }
  EXPECT_EQ(FormatTofReadings(back), text);
}

TEST(TofReadingsTest, MalformedFilesNameTheFileAndLine) {
  const std::string header = "received_s,sensor,stamp_s,range_m,status\n";
  const auto expect_error = [](const std::string& text, const std::string& expected) {
    try {
      ParseTofReadings(text, "bad.csv", 7);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  expect_error("", "bad.csv:0: no header line");
  expect_error("received_s,sensor,stamp_s,range_m\n",
               "bad.csv:1: the header has no column 'status'");
  expect_error(header + "0.1,7,0.1,0.05,ok\n", "bad.csv:2: sensor: expected an integer in 0..6");
  expect_error(header + "0.1,0,0.1,far,ok\n", "bad.csv:2: range_m: expected a finite number");
  expect_error(header + "0.1,0,0.1,0.05,fine\n", "bad.csv:2: status: expected ok, no_target");
  expect_error(header + "0.1,0,0.1\n", "bad.csv:2: expected 5 cells");
}

}  // namespace
}  // namespace testbed::control
