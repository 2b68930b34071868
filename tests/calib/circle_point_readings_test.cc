// The circle point readings file (calib/circle_point_readings.h): what a run
// writes reads back to the same doubles and the same bytes, and every
// malformed file is refused with its file and line.

#include "calib/circle_point_readings.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace testbed::calib {
namespace {

CirclePointReadings Sample() {
  CirclePointReadings r;
  r.nests = {{{1.0, 0.1, 0.2}, {1.0000001, 0.1, 0.2}}, {{1.1, 0.2, 0.3}}, {{0.9, -0.2, 0.3}}};
  for (int j = 0; j < 2; ++j) {
    JointSweep s;
    s.joint = j;
    for (int k = 0; k < 3; ++k) {
      s.q.push_back(Eigen::Vector2d(0.1 * k + j, 1.0 / 3.0 - k));
      s.p_M.push_back(Eigen::Vector3d(0.1 + k, std::sqrt(2.0) * j, -1e-17 * k));
    }
    r.sweeps.push_back(s);
  }
  r.validation = r.sweeps;
  r.validation[1].q.clear();  // a hold-out sweep whose readings were all lost
  r.validation[1].p_M.clear();
  r.workspace.q = {Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(0.5, 0.6)};
  r.workspace.p_M = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6)};
  r.identification.q = {Eigen::Vector2d(0.7, 0.8)};
  r.identification.p_M = {Eigen::Vector3d(7, 8, 9)};
  return r;
}

TEST(CirclePointReadingsTest, WrittenReadingsReadBackExactly) {
  const CirclePointReadings r = Sample();
  const std::string text = FormatCirclePointReadings(r);
  const CirclePointReadings back = ParseCirclePointReadings(text, "r.csv", 2, 3);
  ASSERT_EQ(back.nests.size(), 3u);
  EXPECT_EQ(back.nests[0], r.nests[0]);
  ASSERT_EQ(back.sweeps.size(), 2u);
  for (size_t j = 0; j < 2; ++j) {
    EXPECT_EQ(back.sweeps[j].joint, static_cast<int>(j));
    EXPECT_EQ(back.sweeps[j].q, r.sweeps[j].q);
    EXPECT_EQ(back.sweeps[j].p_M, r.sweeps[j].p_M);
  }
  ASSERT_EQ(back.validation.size(), 2u);
  EXPECT_TRUE(back.validation[1].q.empty());
  EXPECT_EQ(back.workspace.p_M, r.workspace.p_M);
  EXPECT_EQ(back.identification.q, r.identification.q);
  EXPECT_EQ(FormatCirclePointReadings(back), text);
}

void ExpectError(const std::string& text, const std::string& expected) {
  try {
    ParseCirclePointReadings(text, "bad.csv", 2, 1);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(CirclePointReadingsTest, MalformedFilesNameTheFileAndLine) {
  const std::string header = "# c\nset,index,q1_rad,q2_rad,x_m,y_m,z_m\nnest,0,,,1,2,3\n";
  const std::string sweeps = "sweep,1,0.1,0.2,1,2,3\nsweep,2,0.1,0.2,1,2,3\n";
  EXPECT_NO_THROW(ParseCirclePointReadings(header + sweeps, "ok.csv", 2, 1));
  ExpectError("", "bad.csv:0: no header line");
  ExpectError("set,index,q1_rad,x_m,y_m,z_m\n", "bad.csv:1: the header has no column 'q2_rad'");
  ExpectError(header, "bad.csv:3: joint 1 has no sweep reading");
  ExpectError("set,index,q1_rad,q2_rad,x_m,y_m,z_m\n" + sweeps, "base nest 0 has no reading");
  ExpectError(header + "circle,1,0.1,0.2,1,2,3\n", "bad.csv:4: set: expected nest, sweep");
  ExpectError(header + "nest,1,,,1,2,3\n", "bad.csv:4: index: expected an integer in 0..0");
  ExpectError(header + "nest,0,0.1,,1,2,3\n", "bad.csv:4: q1_rad: a nest reading has no joint");
  ExpectError(header + "sweep,3,0.1,0.2,1,2,3\n", "bad.csv:4: index: expected an integer in 1..2");
  ExpectError(header + "sweep,1,0.1,,1,2,3\n", "bad.csv:4: q2_rad: expected a finite number");
  ExpectError(header + "sweep,2,0.1,0.2,1,2,3\nsweep,1,0.1,0.2,1,2,3\n",
              "bad.csv:5: sweep rows of joint 1 after joint 2");
  ExpectError(header + "workspace,1,0.1,0.2,1,2,3\n" + sweeps,
              "bad.csv:4: workspace pose 1: expected pose 0");
  ExpectError(header + "sweep,1,0.1,0.2,1,2\n", "bad.csv:4: expected 7 cells");
}

}  // namespace
}  // namespace testbed::calib
