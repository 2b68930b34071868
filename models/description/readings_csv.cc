#include "models/description/readings_csv.h"

#include <charconv>
#include <utility>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "models/description/shortest_decimal.h"

namespace testbed::models::readings_csv {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r");
    const size_t b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool IsCommentOrBlank(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

// Built by append: GCC 12 misreads "q" + to_string(i) + "_rad" under
// -Wrestrict.
std::string JointColumn(int i) {
  std::string name = "q";
  name.append(std::to_string(i)).append("_rad");
  return name;
}

std::string PointColumns(const std::string& leading, int num_joints) {
  std::string out = leading;
  out.append(", q1_rad..q").append(std::to_string(num_joints)).append("_rad, x_m, y_m, z_m");
  return out;
}

std::string Number(double x) { return models::ShortestDecimal(x); }

void Fail(const std::string& source, int line, const std::string& what) {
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

long ParseInteger(const std::string& cell, const std::string& column, long lo, long hi,
                  const std::string& source, int line) {
  const double value = ParseNumber(cell, column, source, line);
  if (value != std::floor(value) || value < static_cast<double>(lo) ||
      value > static_cast<double>(hi)) {
    Fail(source, line,
         column + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
             ", got '" + cell + "'");
  }
  return static_cast<long>(value);
}

Header::Header(std::vector<std::string> cells, int line, std::string source, std::string expected,
               int num_joints)
    : cells_(std::move(cells)),
      line_(line),
      source_(std::move(source)),
      expected_(std::move(expected)),
      num_joints_(num_joints) {
  for (size_t c = 0; c < cells_.size(); ++c) column_[cells_[c]] = c;
}

size_t Header::Need(const std::string& name) const {
  const auto it = column_.find(name);
  if (it == column_.end()) {
    Fail(source_, line_, "the header has no column '" + name + "' (expected " + expected_ + ")");
  }
  return it->second;
}

std::vector<size_t> Header::JointColumns() const {
  std::vector<size_t> out;
  for (int i = 1; i <= num_joints_; ++i) out.push_back(Need(JointColumn(i)));
  if (Has(JointColumn(num_joints_ + 1))) {
    Fail(source_, line_,
         "the header has more than " + std::to_string(num_joints_) +
             " joint columns: the robot has " + std::to_string(num_joints_) + " joints");
  }
  return out;
}

void Header::CheckRow(const std::vector<std::string>& cells, int line) const {
  if (cells.size() != cells_.size()) {
    Fail(source_, line,
         "expected " + std::to_string(cells_.size()) + " cells as in the header (line " +
             std::to_string(line_) + "), got " + std::to_string(cells.size()));
  }
}

}  // namespace testbed::models::readings_csv
