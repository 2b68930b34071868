// The compliance readings file (calib/compliance_readings.h): both sets and
// each pose's payload read back exactly, and malformed files are refused
// with their file and line.

#include "calib/compliance_readings.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace testbed::calib {
namespace {

PoseMeasurement Pose(double q, std::vector<int> reflectors) {
  PoseMeasurement m;
  m.q = Eigen::Vector2d(q, 1.0 / 3.0);
  for (const int r : reflectors) {
    m.reflectors.push_back(r);
    m.p_T.push_back(Eigen::Vector3d(q, r, 0.1 * r + 1e-9));
  }
  return m;
}

TEST(ComplianceReadingsTest, WrittenReadingsReadBackExactly) {
  ComplianceReadings r;
  r.identification = {Pose(0.1, {0, 1}), Pose(0.2, {1}), Pose(0.3, {0})};
  r.payload_of = {0, 1, 1};
  r.validation = {Pose(0.4, {1, 0})};
  const std::string text = FormatComplianceReadings(r);
  const ComplianceReadings back = ParseComplianceReadings(text, "r.csv", 2, 2, 2);
  ASSERT_EQ(back.identification.size(), 3u);
  EXPECT_EQ(back.payload_of, r.payload_of);
  EXPECT_EQ(back.identification[0].p_T, r.identification[0].p_T);
  EXPECT_EQ(back.identification[2].q, r.identification[2].q);
  ASSERT_EQ(back.validation.size(), 1u);
  EXPECT_EQ(back.validation[0].reflectors, r.validation[0].reflectors);
  EXPECT_EQ(FormatComplianceReadings(back), text);
}

void ExpectError(const std::string& text, const std::string& expected) {
  try {
    ParseComplianceReadings(text, "bad.csv", 2, 2, 2);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(ComplianceReadingsTest, MalformedFilesNameTheFileAndLine) {
  const std::string header = "set,payload,pose,reflector,q1_rad,q2_rad,x_m,y_m,z_m\n";
  const std::string ok = "identification,1,0,0,0.1,0.2,1,2,3\nvalidation,0,1,0,0.1,0.2,1,2,3\n";
  EXPECT_NO_THROW(ParseComplianceReadings(header + ok, "ok.csv", 2, 2, 2));
  ExpectError("", "bad.csv:0: no header line");
  ExpectError("payload,pose,reflector,q1_rad,q2_rad,x_m,y_m,z_m\n",
              "bad.csv:1: the header has no column 'set'");
  ExpectError(header + "fit,0,0,0,0.1,0.2,1,2,3\n", "bad.csv:2: set: expected identification");
  ExpectError(header + "identification,2,0,0,0.1,0.2,1,2,3\n",
              "bad.csv:2: payload: expected an integer in 0..1");
  ExpectError(header + "validation,1,0,0,0.1,0.2,1,2,3\n",
              "bad.csv:2: payload: expected an integer in 0..0");
  ExpectError(header + "identification,0,0,0,0.1,0.2,1,2,3\nidentification,1,0,1,0.1,0.2,1,2,3\n",
              "bad.csv:3: pose 0: the payload differs");
  ExpectError(header + "identification,0,0,0,0.1,0.2,1,2,3\nvalidation,0,0,1,0.1,0.2,1,2,3\n",
              "bad.csv:3: pose 0: rows of one pose in both sets");
  ExpectError(header + "identification,0,0,0,0.1,0.2,1,2,3\n", "no readings after the header");
  ExpectError(header + "identification,0,5,0,0.1,zero,1,2,3\n" + ok,
              "bad.csv:2: q2_rad: expected a finite number");
}

}  // namespace
}  // namespace testbed::calib
