#pragma once
// The text conventions every readings file shares (calib/tracker_readings.h,
// calib/circle_point_readings.h): comma-separated cells, '#' comment lines,
// a header naming the columns, numbers written as the shortest decimals
// that read back as the same doubles, and errors located as
// "source:line: what was expected".

#include <map>
#include <string>
#include <vector>

namespace testbed::models::readings_csv {

/// The cells of one line, trimmed of spaces, tabs and a CRLF line end; a
/// trailing comma gives a last, empty cell.
std::vector<std::string> SplitCommas(const std::string& line);

/// True for a blank line or a '#' comment.
bool IsCommentOrBlank(const std::string& line);

/// "q<i>_rad", the column of joint i (1-based).
std::string JointColumn(int i);

/// "<leading>, q1_rad..q<n>_rad, x_m, y_m, z_m": the columns of a file of
/// tracker points with joint encoders, for messages.
std::string PointColumns(const std::string& leading, int num_joints);

/// The shortest decimal that reads back as `x`.
std::string Number(double x);

/// Throws std::runtime_error("source:line: what").
[[noreturn]] void Fail(const std::string& source, int line, const std::string& what);

/// Parses a finite number from `cell` (the whole cell), or fails naming
/// `column`.
double ParseNumber(const std::string& cell, const std::string& column, const std::string& source,
                   int line);

/// Parses an integer in [lo, hi] from `cell`, or fails naming `column` and
/// the range.
long ParseInteger(const std::string& cell, const std::string& column, long lo, long hi,
                  const std::string& source, int line);

/// A readings file's header line: its columns by name.
class Header {
 public:
  /// `expected` lists the columns for messages ("pose, reflector,
  /// q1_rad..q7_rad, x_m, y_m, z_m"); `num_joints` is for JointColumns().
  Header(std::vector<std::string> cells, int line, std::string source, std::string expected,
         int num_joints = 0);
  /// The column `name`, or fails naming what the header should hold.
  size_t Need(const std::string& name) const;
  bool Has(const std::string& name) const { return column_.count(name) > 0; }
  /// q1_rad..qn_rad; fails if one is missing or there are more.
  std::vector<size_t> JointColumns() const;
  const std::string& Name(size_t c) const { return cells_[c]; }
  /// Fails unless a data row at `line` has one cell per column.
  void CheckRow(const std::vector<std::string>& cells, int line) const;

 private:
  std::vector<std::string> cells_;
  int line_;
  std::string source_, expected_;
  int num_joints_;
  std::map<std::string, size_t> column_;
};

}  // namespace testbed::models::readings_csv
