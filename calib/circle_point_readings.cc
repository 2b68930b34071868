#include "calib/circle_point_readings.h"

#include <optional>
#include <sstream>
#include <stdexcept>

#include "models/description/readings_csv.h"

namespace testbed::calib {

using models::readings_csv::Fail;
using models::readings_csv::JointColumn;
using models::readings_csv::Number;

namespace {

const char* const kSets[] = {"nest", "sweep", "validation", "identification", "workspace"};

void AppendRow(std::string& out, const std::string& set, long index, const Eigen::VectorXd* q,
               int n, const Eigen::Vector3d& p) {
  out.append(set).append(",").append(std::to_string(index));
  for (int i = 0; i < n; ++i) out.append(",").append(q ? Number((*q)[i]) : "");
  for (int a = 0; a < 3; ++a) out.append(",").append(Number(p[a]));
  out.append("\n");
}

void AppendSweeps(std::string& out, const std::string& set, const std::vector<JointSweep>& sweeps,
                  int n) {
  for (const JointSweep& s : sweeps) {
    for (size_t k = 0; k < s.p_M.size(); ++k)
      AppendRow(out, set, s.joint + 1, &s.q[k], n, s.p_M[k]);
  }
}

void AppendPoses(std::string& out, const std::string& set, const PosePoints& poses, int n) {
  for (size_t k = 0; k < poses.q.size(); ++k)
    AppendRow(out, set, static_cast<long>(k), &poses.q[k], n, poses.p_M[k]);
}

// Sweeps read joint by joint: joints ascending, so a joint's rows are
// consecutive.
class SweepAssembler {
 public:
  SweepAssembler(int num_joints, std::string set) : set_(std::move(set)) {
    sweeps_.resize(static_cast<size_t>(num_joints));
    for (int j = 0; j < num_joints; ++j) sweeps_[static_cast<size_t>(j)].joint = j;
  }
  void Add(int joint, const Eigen::VectorXd& q, const Eigen::Vector3d& p, const std::string& source,
           int line) {
    if (joint < last_) {
      Fail(source, line,
           set_ + " rows of joint " + std::to_string(joint + 1) + " after joint " +
               std::to_string(last_ + 1) + ": a set's sweeps come joint by joint, in joint order");
    }
    last_ = joint;
    sweeps_[static_cast<size_t>(joint)].q.push_back(q);
    sweeps_[static_cast<size_t>(joint)].p_M.push_back(p);
  }
  bool empty() const { return last_ < 0; }
  std::vector<JointSweep> Take() { return std::move(sweeps_); }
  const std::vector<JointSweep>& sweeps() const { return sweeps_; }

 private:
  std::string set_;
  std::vector<JointSweep> sweeps_;
  int last_ = -1;
};

}  // namespace

std::string FormatCirclePointReadings(const CirclePointReadings& readings) {
  int n = 0;
  if (!readings.sweeps.empty()) n = static_cast<int>(readings.sweeps.size());
  std::string out =
      "# testbed circle point readings, format 1\n"
      "# set: nest (index: base nest, 0-based; no joint values), sweep and validation (index: the\n"
      "# swept joint, 1-based), identification and workspace (index: pose);\n"
      "# q<i>_rad: joint encoders (rad, chain order); x_m, y_m, z_m: point in the tracker frame "
      "(m)\n"
      "set,index";
  for (int i = 1; i <= n; ++i) out.append(",").append(JointColumn(i));
  out += ",x_m,y_m,z_m\n";
  for (size_t k = 0; k < readings.nests.size(); ++k) {
    for (const Eigen::Vector3d& p : readings.nests[k])
      AppendRow(out, "nest", static_cast<long>(k), nullptr, n, p);
  }
  AppendSweeps(out, "sweep", readings.sweeps, n);
  AppendSweeps(out, "validation", readings.validation, n);
  AppendPoses(out, "identification", readings.identification, n);
  AppendPoses(out, "workspace", readings.workspace, n);
  return out;
}

CirclePointReadings ParseCirclePointReadings(const std::string& text, const std::string& source,
                                             int num_joints, int num_nests) {
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::optional<models::readings_csv::Header> header;
  std::vector<size_t> q_column, p_column;
  size_t set_column = 0, index_column = 0;
  CirclePointReadings out;
  out.nests.resize(static_cast<size_t>(num_nests));
  SweepAssembler sweeps(num_joints, "sweep"), validation(num_joints, "validation");
  while (std::getline(in, line)) {
    ++line_number;
    if (models::readings_csv::IsCommentOrBlank(line)) continue;
    std::vector<std::string> cells = models::readings_csv::SplitCommas(line);
    if (!header) {
      header.emplace(std::move(cells), line_number, source,
                     models::readings_csv::PointColumns("set, index", num_joints), num_joints);
      set_column = header->Need("set");
      index_column = header->Need("index");
      q_column = header->JointColumns();
      for (const char* axis : {"x_m", "y_m", "z_m"}) p_column.push_back(header->Need(axis));
      continue;
    }
    header->CheckRow(cells, line_number);
    const std::string& set = cells[set_column];
    bool known = false;
    for (const char* s : kSets) known = known || set == s;
    if (!known) {
      Fail(source, line_number,
           "set: expected nest, sweep, validation, identification or "
           "workspace, got '" +
               set + "'");
    }
    const bool nest = set == "nest";
    const bool swept = set == "sweep" || set == "validation";
    const long index = models::readings_csv::ParseInteger(
        cells[index_column], "index", nest ? 0 : (swept ? 1 : 0),
        nest ? num_nests - 1 : (swept ? num_joints : 1000000000L), source, line_number);
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) {
      const size_t c = p_column[static_cast<size_t>(a)];
      p[a] = models::readings_csv::ParseNumber(cells[c], header->Name(c), source, line_number);
    }
    if (nest) {
      for (const size_t c : q_column) {
        if (!cells[c].empty())
          Fail(source, line_number, header->Name(c) + ": a nest reading has no joint values");
      }
      out.nests[static_cast<size_t>(index)].push_back(p);
      continue;
    }
    Eigen::VectorXd q(num_joints);
    for (int i = 0; i < num_joints; ++i) {
      const size_t c = q_column[static_cast<size_t>(i)];
      q[i] = models::readings_csv::ParseNumber(cells[c], header->Name(c), source, line_number);
    }
    if (set == "sweep") {
      sweeps.Add(static_cast<int>(index) - 1, q, p, source, line_number);
    } else if (set == "validation") {
      validation.Add(static_cast<int>(index) - 1, q, p, source, line_number);
    } else {
      PosePoints& poses = set == "workspace" ? out.workspace : out.identification;
      if (index != static_cast<long>(poses.q.size())) {
        Fail(source, line_number,
             set + " pose " + std::to_string(index) + ": expected pose " +
                 std::to_string(poses.q.size()) + " (poses numbered 0, 1, ... in file order)");
      }
      poses.q.push_back(q);
      poses.p_M.push_back(p);
    }
  }
  if (!header) Fail(source, line_number, "no header line (set,index,q1_rad,...)");
  for (int k = 0; k < num_nests; ++k) {
    if (out.nests[static_cast<size_t>(k)].empty())
      Fail(source, line_number, "base nest " + std::to_string(k) + " has no reading");
  }
  for (const JointSweep& s : sweeps.sweeps()) {
    if (s.q.empty())
      Fail(source, line_number, "joint " + std::to_string(s.joint + 1) + " has no sweep reading");
  }
  out.sweeps = sweeps.Take();
  if (!validation.empty()) out.validation = validation.Take();
  return out;
}

}  // namespace testbed::calib
