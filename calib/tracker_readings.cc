#include "calib/tracker_readings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "models/description/shortest_decimal.h"

namespace testbed::calib {
namespace {

std::string Number(double x) { return models::ShortestDecimal(x); }

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    // Tolerate spaces around cells and a CRLF line end.
    const size_t a = cell.find_first_not_of(" \t\r");
    const size_t b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// "q<i>_rad", built by append (GCC 12 misreads "q" + to_string(i) + "_rad"
// under -Wrestrict).
std::string JointColumn(int i) {
  std::string name = "q";
  name.append(std::to_string(i)).append("_rad");
  return name;
}

[[noreturn]] void Fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

double ParseNumber(const std::string& cell, const std::string& column, const std::string& source,
                   int line) {
  double value = 0.0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (cell.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    Fail(source, line, column + ": expected a finite number, got '" + cell + "'");
  }
  return value;
}

}  // namespace

std::string FormatTrackerReadings(const std::vector<PoseMeasurement>& readings) {
  const int n = readings.empty() ? 0 : static_cast<int>(readings.front().q.size());
  std::string out =
      "# testbed tracker readings, format 1\n"
      "# pose: robot pose index; reflector: reflector site (0-based, the description's order);\n"
      "# q<i>_rad: joint encoders (rad, chain order); x_m, y_m, z_m: point in the tracker frame (m)\n"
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
  std::vector<std::string> header;
  int header_line = 0;
  std::map<std::string, size_t> column;
  std::vector<size_t> q_column;
  std::array<size_t, 3> p_column{};
  double p_scale = 1.0;
  std::vector<PoseMeasurement> out;
  std::vector<long> pose_ids;
  while (std::getline(in, line)) {
    ++line_number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> cells = SplitCommas(line);
    if (header.empty()) {
      header = cells;
      header_line = line_number;
      for (size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
      const auto need = [&](const std::string& name) {
        const auto it = column.find(name);
        if (it == column.end()) {
          Fail(source, line_number, "the header has no column '" + name + "' (expected pose, "
                                    "reflector, q1_rad..q" + std::to_string(num_joints) +
                                    "_rad, x_m, y_m, z_m)");
        }
        return it->second;
      };
      need("pose");
      need("reflector");
      for (int i = 1; i <= num_joints; ++i) q_column.push_back(need(JointColumn(i)));
      if (column.count(JointColumn(num_joints + 1))) {
        Fail(source, line_number, "the header has more than " + std::to_string(num_joints) +
                                      " joint columns: the robot has " +
                                      std::to_string(num_joints) + " joints");
      }
      const bool metres = column.count("x_m") > 0;
      const char* axes[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        p_column[static_cast<size_t>(a)] = need(std::string(axes[a]) + (metres ? "_m" : "_mm"));
      }
      p_scale = metres ? 1.0 : 1e-3;
      continue;
    }
    if (cells.size() != header.size()) {
      Fail(source, line_number, "expected " + std::to_string(header.size()) +
                                    " cells as in the header (line " +
                                    std::to_string(header_line) + "), got " +
                                    std::to_string(cells.size()));
    }
    const double pose_value = ParseNumber(cells[column["pose"]], "pose", source, line_number);
    const double reflector_value =
        ParseNumber(cells[column["reflector"]], "reflector", source, line_number);
    if (pose_value != std::floor(pose_value) || std::abs(pose_value) > 1e15) {
      Fail(source, line_number, "pose: expected an integer, got '" + cells[column["pose"]] + "'");
    }
    if (reflector_value != std::floor(reflector_value) || reflector_value < 0 ||
        reflector_value >= num_reflectors) {
      Fail(source, line_number, "reflector: expected an integer in 0.." +
                                    std::to_string(num_reflectors - 1) + ", got '" +
                                    cells[column["reflector"]] + "'");
    }
    const long pose = static_cast<long>(pose_value);
    const int reflector = static_cast<int>(reflector_value);
    Eigen::VectorXd q(num_joints);
    for (int i = 0; i < num_joints; ++i) {
      q[i] = ParseNumber(cells[q_column[static_cast<size_t>(i)]],
                         header[q_column[static_cast<size_t>(i)]], source, line_number);
    }
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) {
      const size_t c = p_column[static_cast<size_t>(a)];
      p[a] = p_scale * ParseNumber(cells[c], header[c], source, line_number);
    }
    if (out.empty() || pose_ids.back() != pose) {
      if (std::find(pose_ids.begin(), pose_ids.end(), pose) != pose_ids.end()) {
        Fail(source, line_number, "pose " + std::to_string(pose) +
                                      " appears again after other poses: a pose's rows must be "
                                      "consecutive");
      }
      pose_ids.push_back(pose);
      PoseMeasurement m;
      m.q = q;
      out.push_back(std::move(m));
    } else if (out.back().q != q) {
      Fail(source, line_number, "pose " + std::to_string(pose) +
                                    ": the joint values differ from the pose's first row");
    }
    PoseMeasurement& m = out.back();
    if (std::find(m.reflectors.begin(), m.reflectors.end(), reflector) != m.reflectors.end()) {
      Fail(source, line_number, "pose " + std::to_string(pose) + ": reflector " +
                                    std::to_string(reflector) + " is read twice");
    }
    m.reflectors.push_back(reflector);
    m.p_T.push_back(p);
  }
  if (header.empty()) Fail(source, line_number, "no header line (pose,reflector,q1_rad,...)");
  if (out.empty()) Fail(source, line_number, "no readings after the header");
  return out;
}

}  // namespace testbed::calib
