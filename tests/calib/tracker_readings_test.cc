// Tracker readings files (calib/tracker_readings.h): what a run writes reads
// back as the same readings, bit for bit, and every malformed file gets one
// message naming the file and the line.

#include "calib/tracker_readings.h"

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace testbed::calib {
namespace {

std::vector<PoseMeasurement> SomeReadings() {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<PoseMeasurement> out;
  for (int p = 0; p < 4; ++p) {
    PoseMeasurement m;
    m.q = Eigen::VectorXd(7);
    for (int i = 0; i < 7; ++i) m.q[i] = n(rng);
    for (int r : {2, 0}) {
      if (p == 1 && r == 0) continue;  // one reflector at pose 1
      m.reflectors.push_back(r);
      m.p_T.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)) / 3.0);
    }
    out.push_back(m);
  }
  return out;
}

TEST(TrackerReadingsTest, WrittenReadingsReadBackExactly) {
  const std::vector<PoseMeasurement> written = SomeReadings();
  const std::vector<PoseMeasurement> read =
      ParseTrackerReadings(FormatTrackerReadings(written), "r.csv", 7, 3);
  ASSERT_EQ(read.size(), written.size());
  for (size_t p = 0; p < read.size(); ++p) {
    EXPECT_EQ(read[p].q, written[p].q);  // exact, not near
    EXPECT_EQ(read[p].reflectors, written[p].reflectors);
    ASSERT_EQ(read[p].p_T.size(), written[p].p_T.size());
    for (size_t r = 0; r < read[p].p_T.size(); ++r) EXPECT_EQ(read[p].p_T[r], written[p].p_T[r]);
    EXPECT_TRUE(read[p].covariance_T.empty());
  }
}

// The readings series a run writes (millimetres, extra columns) reads too.
TEST(TrackerReadingsTest, MillimetreColumnsAndExtraColumnsAreRead) {
  const std::string text =
      "reading,pose,reflector,q1_rad,q2_rad,x_mm,y_mm,z_mm,residual_after_mm\n"
      "0,5,1,0.1,0.2,1000,-250,500,0.01\n"
      "1,5,0,0.1,0.2,1001,-251,501,0.02\n"
      "2,9,1,0.3,0.4,900,100,200,0.01\n";
  const std::vector<PoseMeasurement> read = ParseTrackerReadings(text, "s.csv", 2, 2);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].reflectors, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(read[0].p_T[0].x(), 1.0);
  EXPECT_DOUBLE_EQ(read[1].p_T[0].y(), 0.1);
}

void ExpectError(const std::string& text, const std::string& expected) {
  try {
    ParseTrackerReadings(text, "bad.csv", 2, 2);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(TrackerReadingsTest, MalformedFilesNameTheFileAndLine) {
  const std::string header = "# comment\npose,reflector,q1_rad,q2_rad,x_m,y_m,z_m\n";
  ExpectError("", "bad.csv:0: no header line");
  ExpectError(header, "bad.csv:2: no readings after the header");
  ExpectError("pose,reflector,q1_rad,x_m,y_m,z_m\n", "bad.csv:1: the header has no column 'q2_rad'");
  ExpectError("pose,reflector,q1_rad,q2_rad,q3_rad,x_m,y_m,z_m\n",
              "bad.csv:1: the header has more than 2 joint columns");
  ExpectError(header + "0,0,0.1,zero,1,2,3\n", "bad.csv:3: q2_rad: expected a finite number, got 'zero'");
  ExpectError(header + "0,0,0.1,0.2,1,2\n", "bad.csv:3: expected 7 cells");
  ExpectError(header + "0,2,0.1,0.2,1,2,3\n", "bad.csv:3: reflector: expected an integer in 0..1");
  ExpectError(header + "0.5,0,0.1,0.2,1,2,3\n", "bad.csv:3: pose: expected an integer");
  ExpectError(header + "0,0,0.1,0.2,1,2,3\n0,1,0.1,0.3,1,2,3\n",
              "bad.csv:4: pose 0: the joint values differ");
  ExpectError(header + "0,0,0.1,0.2,1,2,3\n0,0,0.1,0.2,1,2,3\n",
              "bad.csv:4: pose 0: reflector 0 is read twice");
  ExpectError(header + "0,0,0.1,0.2,1,2,3\n1,0,0.1,0.2,1,2,3\n0,1,0.1,0.2,1,2,3\n",
              "bad.csv:5: pose 0 appears again");
  ExpectError(header + "0,0,0.1,0.2,1,2,nan\n", "bad.csv:3: z_m: expected a finite number");
}

}  // namespace
}  // namespace testbed::calib
