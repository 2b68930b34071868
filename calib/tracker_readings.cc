#include "calib/tracker_readings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <charconv>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "models/description/readings_csv.h"

namespace testbed::calib {

using models::readings_csv::Fail;
using models::readings_csv::JointColumn;
using models::readings_csv::Number;
using models::readings_csv::ParseNumber;
using models::readings_csv::SplitCommas;

std::string FormatTrackerReadings(const std::vector<PoseMeasurement>& readings) {
  const int n = readings.empty() ? 0 : static_cast<int>(readings.front().q.size());
  std::string out =
      "# testbed tracker readings, format 1\n"
      "# pose: robot pose index; reflector: reflector site (0-based, the description's order);\n"
      "# q<i>_rad: joint encoders (rad, chain order); x_m, y_m, z_m: point in the tracker frame "
      "(m)\n"
      "pose,reflector";
  for (int i = 1; i <= n; ++i) out.append(",").append(JointColumn(i));
  out += ",x_m,y_m,z_m\n";
  for (size_t p = 0; p < readings.size(); ++p) {
    const PoseMeasurement& m = readings[p];
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      out += std::to_string(p) + "," + std::to_string(m.reflectors[r]);
      for (Eigen::Index i = 0; i < m.q.size(); ++i) out.append(",").append(Number(m.q[i]));
      for (int a = 0; a < 3; ++a) out.append(",").append(Number(m.p_T[r][a]));
      out += "\n";
    }
  }
  return out;
}

std::vector<PoseMeasurement> ParseTrackerReadings(const std::string& text,
                                                  const std::string& source, int num_joints,
                                                  int num_reflectors) {
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::optional<models::readings_csv::Header> header;
  std::vector<size_t> q_column;
  std::array<size_t, 3> p_column{};
  size_t pose_column = 0, reflector_column = 0;
  double p_scale = 1.0;
  std::vector<PoseMeasurement> out;
  std::vector<long> pose_ids;
  while (std::getline(in, line)) {
    ++line_number;
    if (models::readings_csv::IsCommentOrBlank(line)) continue;
    std::vector<std::string> cells = SplitCommas(line);
    if (!header) {
      header.emplace(std::move(cells), line_number, source,
                     models::readings_csv::PointColumns("pose, reflector", num_joints), num_joints);
      pose_column = header->Need("pose");
      reflector_column = header->Need("reflector");
      q_column = header->JointColumns();
      const bool metres = header->Has("x_m");
      const char* axes[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        p_column[static_cast<size_t>(a)] =
            header->Need(std::string(axes[a]) + (metres ? "_m" : "_mm"));
      }
      p_scale = metres ? 1.0 : 1e-3;
      continue;
    }
    header->CheckRow(cells, line_number);
    const double pose_value = ParseNumber(cells[pose_column], "pose", source, line_number);
    const double reflector_value =
        ParseNumber(cells[reflector_column], "reflector", source, line_number);
    if (pose_value != std::floor(pose_value) || std::abs(pose_value) > 1e15) {
      Fail(source, line_number, "pose: expected an integer, got '" + cells[pose_column] + "'");
    }
    if (reflector_value != std::floor(reflector_value) || reflector_value < 0 ||
        reflector_value >= num_reflectors) {
      Fail(source, line_number,
           "reflector: expected an integer in 0.." + std::to_string(num_reflectors - 1) +
               ", got '" + cells[reflector_column] + "'");
    }
    const long pose = static_cast<long>(pose_value);
    const int reflector = static_cast<int>(reflector_value);
    Eigen::VectorXd q(num_joints);
    for (int i = 0; i < num_joints; ++i) {
      q[i] = ParseNumber(cells[q_column[static_cast<size_t>(i)]],
                         header->Name(q_column[static_cast<size_t>(i)]), source, line_number);
    }
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) {
      const size_t c = p_column[static_cast<size_t>(a)];
      p[a] = p_scale * ParseNumber(cells[c], header->Name(c), source, line_number);
    }
    if (out.empty() || pose_ids.back() != pose) {
      if (std::find(pose_ids.begin(), pose_ids.end(), pose) != pose_ids.end()) {
        Fail(source, line_number,
             "pose " + std::to_string(pose) +
                 " appears again after other poses: a pose's rows must be "
                 "consecutive");
      }
      pose_ids.push_back(pose);
      PoseMeasurement m;
      m.q = q;
      out.push_back(std::move(m));
    } else if (out.back().q != q) {
      Fail(source, line_number,
           "pose " + std::to_string(pose) + ": the joint values differ from the pose's first row");
    }
    PoseMeasurement& m = out.back();
    if (std::find(m.reflectors.begin(), m.reflectors.end(), reflector) != m.reflectors.end()) {
      Fail(source, line_number,
           "pose " + std::to_string(pose) + ": reflector " + std::to_string(reflector) +
               " is read twice");
    }
    m.reflectors.push_back(reflector);
    m.p_T.push_back(p);
  }
  if (!header) Fail(source, line_number, "no header line (pose,reflector,q1_rad,...)");
  if (out.empty()) Fail(source, line_number, "no readings after the header");
  return out;
}

std::vector<PoseMeasurement> WithDatasheetCovariances(std::vector<PoseMeasurement> readings,
                                                      const models::LaserTrackerOptions& spec) {
  for (PoseMeasurement& m : readings) {
    for (const Eigen::Vector3d& p : m.p_T)
      m.covariance_T.push_back(models::CartesianCovariance(spec, p));
  }
  return readings;
}

}  // namespace testbed::calib
