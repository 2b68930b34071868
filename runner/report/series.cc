#include "runner/report/series.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "runner/report/report.h"

namespace testbed::runner {

Series::Series(std::string stem, std::vector<std::string> columns, bool enabled)
    : stem_(std::move(stem)), columns_(std::move(columns)), enabled_(enabled) {}

size_t Series::Column(const std::string& column) const {
  for (size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c] == column) return c;
  }
  throw std::invalid_argument("series " + stem_ + " has no column '" + column + "'");
}

void Series::Append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument("series " + stem_ + ": a row of " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  if (enabled_) values_.insert(values_.end(), row.begin(), row.end());
}

void Series::Plot(SeriesPlot plot) {
  Column(plot.x);
  for (const std::string& y : plot.y) Column(y);
  plots_.push_back(std::move(plot));
}

void Series::MarkSpan(double start, double end, std::string label) {
  if (enabled_) events_.push_back({start, end, std::move(label)});
}

std::string Series::EventsCsv() const {
  std::string text = "start_s,end_s,event\n";
  for (const SeriesEvent& e : events_) {
    std::string label = e.label;
    for (char& c : label) {
      if (c == ',' || c == '\n') c = ';';
    }
    text += SeriesNumber(e.start) + "," + SeriesNumber(e.end) + "," + label + "\n";
  }
  return text;
}

std::string SeriesNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 9);
  return ec == std::errc() ? std::string(buf, end) : std::string();
}

std::string Series::ToCsv() const {
  std::string text;
  for (size_t c = 0; c < columns_.size(); ++c) text += (c == 0 ? "" : ",") + columns_[c];
  text += "\n";
  const size_t n = columns_.size();
  for (size_t r = 0; r < rows(); ++r) {
    for (size_t c = 0; c < n; ++c) {
      if (c > 0) text += ',';
      text += SeriesNumber(values_[r * n + c]);
    }
    text += '\n';
  }
  return text;
}

std::vector<std::string> NumberedColumns(const std::string& prefix, int n,
                                         const std::string& unit) {
  std::vector<std::string> columns;
  for (int i = 1; i <= n; ++i) columns.push_back(prefix + std::to_string(i) + "_" + unit);
  return columns;
}

void WriteSeriesFiles(const std::string& out_dir, const std::vector<Series>& series) {
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "series";
  bool created = false;
  for (const Series& s : series) {
    if (!s.enabled()) continue;
    if (!created) std::filesystem::create_directories(dir);
    created = true;
    WriteFileAtomically((dir / (s.stem() + ".csv")).string(), s.ToCsv());
    if (!s.events().empty()) {
      WriteFileAtomically((dir / (s.stem() + ".events.csv")).string(), s.EventsCsv());
    }
  }
}

}  // namespace testbed::runner
