#pragma once
// Time series and per-sample results a step records while it runs (tracking
// errors per control tick, tracker readings with their residuals), written
// as DIR/series/<step>_<what>.csv and plotted on DIR/index.html. Numbers
// only, units in the column names (`time_s`, `q1_rad`, `residual_mm`); a
// missing value (a lost reading) is NaN and an empty CSV field.

#include <string>
#include <vector>

namespace testbed::runner {

/// How the report page draws some columns of a series.
struct SeriesPlot {
  enum class Kind {
    kLine,     ///< y over x, joined (x increasing: time, index)
    kScatter,  ///< y over x, points only
    kBars,     ///< y per x category (a histogram's bins)
  };
  std::string title;
  std::string x;               ///< a column name
  std::vector<std::string> y;  ///< column names, one dataset each
  Kind kind = Kind::kLine;
  bool log_y = false;  ///< a logarithmic y axis (residuals spanning decades)
};

/// Something that happened during a series, drawn on its plots over time
/// (x = time_s): an instant (end == start: a trip and its reason, a mode
/// change, a sensor lost) or an interval (a contact).
struct SeriesEvent {
  double start = 0.0;
  double end = 0.0;
  std::string label;
};

class Series {
 public:
  /// `stem` names the file (`<step>_<what>`); a disabled series drops every
  /// row (Monte Carlo trials after the first record nothing).
  Series(std::string stem, std::vector<std::string> columns, bool enabled = true);

  const std::string& stem() const { return stem_; }
  const std::vector<std::string>& columns() const { return columns_; }
  bool enabled() const { return enabled_; }
  size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  /// Row r, column c.
  double at(size_t r, size_t c) const { return values_[r * columns_.size() + c]; }
  /// The index of `column`; throws std::invalid_argument if there is none.
  size_t Column(const std::string& column) const;

  /// Appends one row; throws std::invalid_argument unless it has one value
  /// per column.
  void Append(const std::vector<double>& row);

  /// Adds a plot of this series to the report page; throws
  /// std::invalid_argument for a column it does not have.
  void Plot(SeriesPlot plot);
  const std::vector<SeriesPlot>& plots() const { return plots_; }

  /// Records an event at x = `at` (the series' time_s), or over [start, end].
  /// Nothing when the series is disabled.
  void Mark(double at, std::string label) { MarkSpan(at, at, std::move(label)); }
  void MarkSpan(double start, double end, std::string label);
  const std::vector<SeriesEvent>& events() const { return events_; }
  /// The events as CSV: start_s,end_s,event (commas in a label become ';').
  std::string EventsCsv() const;

  /// The CSV text: the header, then one line per row, each number with 9
  /// significant digits (locale-independent, so the same run gives the same
  /// bytes), NaN as an empty field.
  std::string ToCsv() const;

 private:
  std::string stem_;
  std::vector<std::string> columns_;
  bool enabled_ = true;
  std::vector<double> values_;  // row-major
  std::vector<SeriesPlot> plots_;
  std::vector<SeriesEvent> events_;
};

/// Column names `prefix1_unit`, …, `prefixN_unit` (e.g. q1_rad … q7_rad).
std::vector<std::string> NumberedColumns(const std::string& prefix, int n, const std::string& unit);

/// The text of one CSV number (see Series::ToCsv).
std::string SeriesNumber(double v);

/// Writes every enabled series as DIR/series/<stem>.csv, and its events (if
/// any) as DIR/series/<stem>.events.csv (each atomically).
void WriteSeriesFiles(const std::string& out_dir, const std::vector<Series>& series);

}  // namespace testbed::runner
