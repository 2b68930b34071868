#include "runner/report/report_page.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "runner/report/html.h"
#include "runner/report/page_summary.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Points per dataset: 2 × kBuckets at most, enough for a 900-pixel plot.
constexpr size_t kBuckets = 600;
// Frames shown in the strip (evenly spaced over the run).
constexpr size_t kStripFrames = 12;

// Six significant digits are plenty on a plot and keep the page small; NaN
// becomes null (a gap).
Json PlotNumber(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 6);
  double rounded = v;
  std::from_chars(buf, end, rounded);
  return rounded;
}

std::string PlotLabel(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 4);
  return std::string(buf, end);
}

const char* KindName(SeriesPlot::Kind kind) {
  switch (kind) {
    case SeriesPlot::Kind::kLine:
      return "line";
    case SeriesPlot::Kind::kScatter:
      return "scatter";
    case SeriesPlot::Kind::kBars:
      return "bars";
  }
  return "line";
}

std::vector<double> ColumnValues(const Series& s, size_t c) {
  std::vector<double> v(s.rows());
  for (size_t r = 0; r < s.rows(); ++r) v[r] = s.at(r, c);
  return v;
}

Json SeriesPlotJson(const Series& s, const SeriesPlot& plot, const std::string& id) {
  Json j;
  j["id"] = id;
  j["title"] = plot.title;
  j["kind"] = KindName(plot.kind);
  j["x"] = plot.x;
  if (plot.log_y) j["log_y"] = true;
  const std::vector<double> x = ColumnValues(s, s.Column(plot.x));
  if (plot.kind == SeriesPlot::Kind::kBars) {
    j["labels"] = Json::array();
    for (double v : x) j["labels"].push_back(PlotLabel(v));
  }
  j["datasets"] = Json::array();
  for (const std::string& column : plot.y) {
    const std::vector<double> y = ColumnValues(s, s.Column(column));
    Json d;
    d["label"] = column;
    if (column.find("planned") != std::string::npos) d["dashed"] = true;
    if (plot.kind == SeriesPlot::Kind::kBars) {
      d["values"] = Json::array();
      for (double v : y) d["values"].push_back(PlotNumber(v));
    } else {
      d["points"] = Json::array();
      for (size_t r : DecimatedRows(y, kBuckets))
        d["points"].push_back(Json::array({PlotNumber(x[r]), PlotNumber(y[r])}));
    }
    j["datasets"].push_back(d);
  }
  // Events over time: on every plot whose x axis is the series' time.
  if (plot.x == "time_s" && !s.events().empty()) {
    j["events"] = Json::array();
    for (const SeriesEvent& e : s.events()) {
      j["events"].push_back(Json::array({PlotNumber(e.start), PlotNumber(e.end), e.label}));
    }
  }
  return j;
}

std::string PointLabel(const Report& report, const PointReport& point) {
  std::string label;
  for (size_t k = 0; k < report.sweep_keys.size(); ++k)
    label += (k == 0 ? "" : ", ") + point.values[k];
  return label;
}

// A metric's Monte Carlo spread at a point: its p05 and p95, if summarised.
std::optional<std::pair<double, double>> Band(const PointReport& p, const std::string& base) {
  const auto low = p.metrics.find(base + ".p05");
  const auto high = p.metrics.find(base + ".p95");
  if (low == p.metrics.end() || high == p.metrics.end()) return std::nullopt;
  return std::make_pair(low->second, high->second);
}

// A sweep: each expected metric against the first swept key, one panel per
// value of the other keys; under Monte Carlo the p05 – p95 band of the
// trials around the judged value, and every trial as a point (hidden until
// its legend entry is clicked); each point coloured by its verdict on that
// expectation; the bounds dashed.
std::vector<Json> SweepPlotsJson(const Report& report, const TrialValues& trials) {
  std::vector<Json> plots;
  if (report.points.empty()) return plots;
  // Panels: the points grouped by their values of keys 2, 3, …, in order.
  std::vector<std::string> panel_names;
  std::vector<std::vector<size_t>> panels;
  for (size_t p = 0; p < report.points.size(); ++p) {
    std::string name;
    for (size_t k = 1; k < report.sweep_keys.size(); ++k) {
      if (!name.empty()) name += ", ";
      name += report.sweep_keys[k] + " = " + report.points[p].values[k];
    }
    const auto it = std::find(panel_names.begin(), panel_names.end(), name);
    if (it == panel_names.end()) {
      panel_names.push_back(name);
      panels.push_back({p});
    } else {
      panels[static_cast<size_t>(it - panel_names.begin())].push_back(p);
    }
  }
  std::set<std::string> seen;
  for (size_t e_index = 0; e_index < report.points.front().expectations.size(); ++e_index) {
    const ExpectationResult& e = report.points.front().expectations[e_index];
    const std::string metric = e.judged.empty() ? e.metric : e.judged;
    if (!seen.insert(metric).second) continue;
    // The summarised metric a ".mean" (or ".max") judgement was made on.
    const size_t dot = metric.rfind('.');
    const std::string base = dot == std::string::npos ? metric : metric.substr(0, dot);
    for (size_t panel = 0; panel < panels.size(); ++panel) {
      Json j;
      j["id"] = "sweep" + std::to_string(plots.size());
      j["title"] = metric + " over " + report.sweep_keys.front() +
                   (panel_names[panel].empty() ? "" : " (" + panel_names[panel] + ")");
      j["kind"] = "category";
      j["x"] = report.sweep_keys.front();
      j["labels"] = Json::array();
      Json values = Json::array(), verdicts = Json::array(), low = Json::array(),
           high = Json::array(), band_low = Json::array(), band_high = Json::array(),
           trial_points = Json::array();
      bool banded = false;
      for (size_t p : panels[panel]) {
        const PointReport& point = report.points[p];
        j["labels"].push_back(point.values.front());
        if (p < trials.size() && base != metric) {
          const auto values_of = trials[p].find(base);
          if (values_of != trials[p].end()) {
            for (const double v : values_of->second)
              trial_points.push_back(Json::array({point.values.front(), PlotNumber(v)}));
          }
        }
        const auto it = point.metrics.find(metric);
        values.push_back(it == point.metrics.end() ? Json(nullptr) : PlotNumber(it->second));
        const ExpectationResult* judged =
            e_index < point.expectations.size() ? &point.expectations[e_index] : nullptr;
        verdicts.push_back(judged != nullptr && judged->passed);
        low.push_back(e.min ? PlotNumber(*e.min) : Json(nullptr));
        high.push_back(e.max ? PlotNumber(*e.max) : Json(nullptr));
        const auto band = base != metric ? Band(point, base) : std::nullopt;
        banded = banded || band.has_value();
        band_low.push_back(band ? PlotNumber(band->first) : Json(nullptr));
        band_high.push_back(band ? PlotNumber(band->second) : Json(nullptr));
      }
      j["datasets"] =
          Json::array({Json{{"label", metric}, {"values", values}, {"verdicts", verdicts}}});
      if (banded) {
        j["datasets"].push_back({{"label", base + " p05"}, {"values", band_low}, {"band", "low"}});
        j["datasets"].push_back(
            {{"label", base + " p95"}, {"values", band_high}, {"band", "high"}});
      }
      if (!trial_points.empty()) {
        j["datasets"].push_back({{"label", base + " per trial"}, {"trials", trial_points}});
      }
      if (e.min) j["datasets"].push_back({{"label", "min"}, {"values", low}, {"dashed", true}});
      if (e.max) j["datasets"].push_back({{"label", "max"}, {"values", high}, {"dashed", true}});
      plots.push_back(j);
    }
  }
  return plots;
}

void Canvas(const Json& plot, std::ostringstream& os) {
  os << "<figure><figcaption>" << HtmlEscape(plot["title"].get<std::string>())
     << "</figcaption><canvas id=\"" << plot["id"].get<std::string>()
     << "\" width=\"900\" height=\"320\"></canvas></figure>\n";
}

// Collects script errors and console.error calls before anything else runs.
constexpr const char* kErrorCapture = R"(<script>
window.pageErrors = [];
window.addEventListener('error', (e) => window.pageErrors.push('script error: ' + e.message));
(function () {
  const original = console.error.bind(console);
  console.error = (...args) => { window.pageErrors.push('console.error: ' + args.join(' ')); original(...args); };
})();
</script>
)";

// Draws every plot, then checks each canvas holds coloured (data) pixels and
// writes the verdict into #status.
constexpr const char* kDrawScript = R"(<script>
(function () {
  const errors = window.pageErrors;
  const status = document.getElementById('status');
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2',
                   '#17becf', '#bcbd22', '#7f7f7f'];
  const charts = [];
  // Coloured pixels inside the plot area (the legend's swatches are
  // coloured too): a plot whose data drew has some.
  const colouredPixels = (chart) => {
    const a = chart.chartArea, r = chart.currentDevicePixelRatio || 1;
    const px = chart.ctx.getImageData(a.left * r, a.top * r, (a.right - a.left) * r,
                                      (a.bottom - a.top) * r).data;
    let coloured = 0;
    for (let i = 0; i < px.length; i += 4) {
      const hi = Math.max(px[i], px[i + 1], px[i + 2]), lo = Math.min(px[i], px[i + 1], px[i + 2]);
      if (px[i + 3] > 0 && hi - lo > 60) ++coloured;
    }
    return coloured;
  };
  try {
    const data = JSON.parse(document.getElementById('page-data').textContent);
    if (typeof Chart === 'undefined') {
      throw new Error('Chart.js did not load (chart.min.js beside this page)');
    }
    for (const p of data.plots) {
      const categorical = Array.isArray(p.labels);
      // A planned column (dashed) takes the colour of its measured twin.
      let solid = 0, dashed = 0;
      const datasets = p.datasets.map((d) => {
        // A Monte Carlo band: grey lines, the area between them filled.
        const color = d.band ? '#9e9e9e'
                             : palette[(d.dashed ? dashed++ : solid++) % palette.length];
        const set = {
          label: d.label, borderColor: color, backgroundColor: color, borderWidth: 1.5,
          borderDash: d.dashed ? [6, 3] : [],
          pointRadius: p.kind === 'scatter' ? 2 : (p.kind === 'category' && !d.band ? 3 : 0),
          data: categorical ? d.values : d.points.map((xy) => ({x: xy[0], y: xy[1]})),
        };
        // Every trial of a study: small points over the category, shown on
        // demand (a click on the legend entry).
        if (d.trials) {
          Object.assign(set, {data: d.trials.map(([x, y]) => ({x, y})), showLine: false,
                              pointRadius: 2.5, hidden: true, borderColor: 'rgba(90,90,90,0.6)',
                              backgroundColor: 'rgba(90,90,90,0.45)'});
        }
        if (d.band === 'high') { set.fill = '-1'; set.backgroundColor = 'rgba(158,158,158,0.25)'; }
        // Each point's verdict on the expectation: green met, red missed.
        if (d.verdicts) {
          set.pointRadius = 5;
          set.pointBackgroundColor = d.verdicts.map((ok) => (ok ? '#2e7d32' : '#b00020'));
          set.pointBorderColor = set.pointBackgroundColor;
        }
        return set;
      });
      const type = {line: 'line', scatter: 'scatter', bars: 'bar', category: 'line'}[p.kind];
      // Events: a dashed line and its label at an instant, a shaded band
      // over an interval; counted, so that the check below sees them drawn.
      const events = {id: 'events', afterDatasetsDraw(chart) {
        // The data's pixels are counted before the events are drawn over them.
        chart.$dataPixels = colouredPixels(chart);
        const xs = chart.scales.x, area = chart.chartArea, ctx = chart.ctx;
        chart.$eventsDrawn = 0;
        ctx.save();
        ctx.font = '11px sans-serif';
        for (const [start, end, label] of p.events || []) {
          const x0 = xs.getPixelForValue(start), x1 = xs.getPixelForValue(end);
          if (!(x1 >= area.left - 1 && x0 <= area.right + 1)) continue;
          if (end > start) {
            ctx.fillStyle = 'rgba(176,0,32,0.12)';
            ctx.fillRect(x0, area.top, Math.max(x1 - x0, 1), area.bottom - area.top);
          } else {
            ctx.strokeStyle = '#b00020';
            ctx.setLineDash([4, 3]);
            ctx.beginPath(); ctx.moveTo(x0, area.top); ctx.lineTo(x0, area.bottom); ctx.stroke();
            ctx.setLineDash([]);
            ctx.fillStyle = '#b00020';
            ctx.fillText(label, x0 + 3, area.top + 12 + 13 * (chart.$eventsDrawn % 4));
          }
          ++chart.$eventsDrawn;
        }
        ctx.restore();
      }};
      const x = {title: {display: true, text: p.x}};
      if (!categorical) x.type = 'linear';
      const y = p.log_y ? {type: 'logarithmic'} : {};
      charts.push({p, chart: new Chart(document.getElementById(p.id), {
        type, data: categorical ? {labels: p.labels, datasets} : {datasets},
        options: {animation: false, responsive: false, spanGaps: false,
                  plugins: {legend: {labels: {boxWidth: 12}}}, scales: {x, y}},
        plugins: [events],
      })});
    }
  } catch (e) {
    errors.push(String((e && e.stack) || e));
  }
  setTimeout(() => {
    let events = 0;
    for (const {p, chart} of charts) {
      if ((chart.$dataPixels || 0) < 20) errors.push('plot "' + p.title + '" drew no data');
      // Every event inside the plotted time range must have been drawn.
      const xs = chart.scales.x;
      const inside = (p.events || []).filter(([a, b]) => b >= xs.min && a <= xs.max).length;
      if ((chart.$eventsDrawn || 0) < inside) {
        errors.push('plot "' + p.title + '" drew ' + (chart.$eventsDrawn || 0) + ' of its ' +
                    inside + ' events');
      }
      events += chart.$eventsDrawn || 0;
    }
    status.textContent = errors.length ? 'errors:\n' + errors.join('\n')
                                       : 'ok: ' + charts.length + ' plots' +
                                             (events ? ', ' + events + ' events marked' : '');
    status.className = errors.length ? 'bad' : 'good';
  }, 0);
})();
</script>
)";

}  // namespace

std::vector<size_t> DecimatedRows(const std::vector<double>& y, size_t buckets) {
  std::vector<size_t> rows;
  if (y.size() <= 2 * buckets) {
    for (size_t r = 0; r < y.size(); ++r) rows.push_back(r);
    return rows;
  }
  const size_t size = (y.size() + buckets - 1) / buckets;
  for (size_t begin = 0; begin < y.size(); begin += size) {
    const size_t end = std::min(y.size(), begin + size);
    size_t lo = end, hi = end;
    for (size_t r = begin; r < end; ++r) {
      if (std::isnan(y[r])) continue;
      if (lo == end || y[r] < y[lo]) lo = r;
      if (hi == end || y[r] > y[hi]) hi = r;
    }
    if (lo == end) {
      rows.push_back(begin);  // all NaN: keep the gap
    } else {
      rows.push_back(std::min(lo, hi));
      if (lo != hi) rows.push_back(std::max(lo, hi));
    }
  }
  return rows;
}

std::string ReportPageHtml(const Report& report, const PageContent& content) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
     << HtmlEscape(report.scenario) << " - testbed report</title>\n"
     << HtmlStyle() << kErrorCapture;
  if (content.chart_js) os << "<script src=\"chart.min.js\"></script>\n";
  os << "</head><body>\n<h1>" << HtmlEscape(report.scenario) << "</h1>\n<p>"
     << HtmlEscape(report.description) << "</p>\n";
  SummaryBlockHtml(report, content.steps, os);
  // The video, where there is one, is what a reader watches first.
  if (content.video) {
    os << "<video controls preload=\"metadata\" src=\"video.mp4\"></video>\n"
          "<p class=\"note\"><a href=\"video.mp4\">video.mp4</a></p>\n";
  }
  os << "<p class=\"note\">Seed " << report.seed;
  if (report.trials > 1)
    os << ", " << report.trials << " Monte Carlo trials (metrics are summaries)";
  if (!report.points.empty()) os << ", " << report.points.size() << " sweep points";
  os << ". <a href=\"report.json\">report.json</a></p>\n";
  if (report.mujoco_warning_count > 0) {
    os << "<p class=\"missed\">MuJoCo warned " << report.mujoco_warning_count
       << " time(s) during this run; the first: " << HtmlEscape(report.mujoco_warnings.front())
       << "</p>\n";
  }
  if (!content.chart_js) {
    os << "<p class=\"missed\">Chart.js was not found when this page was written "
          "(Debian package libjs-chart.js): no plots.</p>\n";
  }

  Json plots = Json::array();
  if (report.points.empty()) {
    os << "<h2>Metrics</h2>\n";
    GroupedMetricTablesHtml(report.metrics, report.expectations, content.steps, os);
  } else {
    os << "<h2>Sweep</h2>\n";
    for (const Json& plot : SweepPlotsJson(report, content.trials)) {
      Canvas(plot, os);
      plots.push_back(plot);
    }
    std::vector<std::vector<std::string>> rows;
    for (size_t p = 0; p < report.points.size(); ++p) {
      std::vector<std::string> row = {std::to_string(p), PointLabel(report, report.points[p]),
                                      report.points[p].passed ? "ok" : "MISSED"};
      rows.push_back(row);
    }
    std::string keys;
    for (const std::string& k : report.sweep_keys) keys += (keys.empty() ? "" : ", ") + k;
    HtmlTable({"point", keys, "verdict"}, rows, os);
    for (size_t p = 0; p < report.points.size(); ++p) {
      os << "<h3>Point " << p << ": " << HtmlEscape(PointLabel(report, report.points[p]))
         << "</h3>\n";
      GroupedMetricTablesHtml(report.points[p].metrics, report.points[p].expectations,
                              content.steps, os);
    }
  }

  if (!report.tables.empty()) os << "<h2>Tables</h2>\n";
  for (const Table& t : report.tables) {
    os << "<h3>" << HtmlEscape(t.title) << "</h3>\n";
    HtmlTable(t.columns, t.rows, os);
  }

  if (!content.series.empty()) {
    os << "<h2 id=\"series\">Series</h2>\n<p class=\"note\">Files in <a href=\"series/\">series/</a>";
    if (report.trials > 1 || !report.points.empty())
      os << " (of the first run: trial 0" << (report.points.empty() ? "" : " of point 0") << ")";
    os << "; plots keep each bucket's smallest and largest value when a series has more than "
       << 2 * kBuckets << " rows.</p>\n";
  }
  for (const Series* s : content.series) {
    os << "<h3>" << HtmlEscape(s->stem()) << "</h3>\n<p class=\"note\"><a href=\"series/"
       << HtmlEscape(s->stem()) << ".csv\">" << HtmlEscape(s->stem()) << ".csv</a>: " << s->rows()
       << " rows, " << s->columns().size() << " columns</p>\n";
    if (s->rows() == 0) continue;
    for (const SeriesPlot& plot : s->plots()) {
      const Json j = SeriesPlotJson(*s, plot, "plot" + std::to_string(plots.size()));
      Canvas(j, os);
      plots.push_back(j);
    }
  }

  if (!content.frames.empty()) {
    os << "<h2>Frames</h2>\n<p class=\"note\">" << content.frames.size()
       << " frames in <a href=\"frames/\">frames/</a></p>\n";
    if (content.video) os << "<p class=\"note\">The video is at the top of the page.</p>\n";
    os << "<div class=\"strip\">";
    const size_t n = content.frames.size();
    const size_t shown = std::min(n, kStripFrames);
    for (size_t i = 0; i < shown; ++i) {
      const std::string& f = content.frames[shown == 1 ? 0 : i * (n - 1) / (shown - 1)];
      os << "<a href=\"" << HtmlEscape(f) << "\"><img src=\"" << HtmlEscape(f) << "\" alt=\""
         << HtmlEscape(f) << "\"></a>";
    }
    os << "</div>\n";
  }

  os << "<h2>Page check</h2>\n<pre id=\"status\">drawing...</pre>\n";
  std::string data = Json{{"plots", plots}}.dump();
  // Inside <script>, "</" would end the element early.
  for (size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
    data.replace(at, 2, "<\\/");
  os << "<script type=\"application/json\" id=\"page-data\">" << data << "</script>\n"
     << kDrawScript << "<p class=\"note\">testbed "
     << HtmlEscape(report.versions.count("testbed") ? report.versions.at("testbed") : "")
     << "</p>\n</body></html>\n";
  return os.str();
}

std::string ChartJsSource() {
#ifdef TESTBED_CHART_JS
  if (fs::exists(TESTBED_CHART_JS)) return TESTBED_CHART_JS;
#endif
  return "";
}

void WriteReportPage(const std::string& out_dir, const Report& report,
                     const std::vector<Series>& series, const std::vector<PageStep>& steps,
                     const TrialValues& trials) {
  const fs::path out(out_dir);
  PageContent content;
  content.steps = steps;
  content.trials = trials;
  for (const Series& s : series) {
    if (s.enabled()) content.series.push_back(&s);
  }
  std::error_code ec;
  if (fs::is_directory(out / "frames", ec)) {
    for (const auto& entry : fs::directory_iterator(out / "frames")) {
      if (entry.path().extension() == ".png")
        content.frames.push_back("frames/" + entry.path().filename().string());
    }
    std::sort(content.frames.begin(), content.frames.end());
  }
  content.video = fs::is_regular_file(out / "video.mp4", ec);
  const std::string chart_js = ChartJsSource();
  content.chart_js = !chart_js.empty();
  if (content.chart_js) {
    std::ifstream in(chart_js, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    WriteFileAtomically((out / "chart.min.js").string(), text.str());
  }
  WriteFileAtomically((out / "index.html").string(), ReportPageHtml(report, content));
}

}  // namespace testbed::runner
