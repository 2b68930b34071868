#include "runner/report/html.h"

#include <sstream>

namespace testbed::runner {

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void HtmlTable(const std::vector<std::string>& columns,
               const std::vector<std::vector<std::string>>& rows, std::ostringstream& os,
               const std::string& css_class) {
  os << "<table" << (css_class.empty() ? "" : " class=\"" + css_class + "\"") << "><tr>";
  for (const std::string& c : columns) os << "<th>" << HtmlEscape(c) << "</th>";
  os << "</tr>\n";
  for (const auto& row : rows) {
    os << "<tr>";
    for (const std::string& cell : row) {
      const bool missed = cell.rfind("MISSED", 0) == 0;
      os << (missed         ? "<td class=\"missed\">"
             : cell == "ok" ? "<td class=\"ok\">"
                            : "<td>")
         << HtmlEscape(cell) << "</td>";
    }
    os << "</tr>\n";
  }
  os << "</table>\n";
}

const char* HtmlStyle() {
  return R"(<style>
body { font-family: sans-serif; margin: 1.5em auto; max-width: 960px; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
th { background: #f0f0f0; } td:first-child, th:first-child { text-align: left; }
td.ok { color: #176b1f; } td.missed { color: #b00020; font-weight: bold; }
.verdict { display: inline-block; padding: 2px 10px; border-radius: 4px; color: #fff; }
.passed { background: #2e7d32; } .failed { background: #b00020; }
figure { margin: 1em 0; } figcaption { font-weight: bold; margin-bottom: 0.3em; }
.strip img { width: 300px; margin: 2px; border: 1px solid #ccc; }
video { max-width: 100%; }
pre#status { background: #f6f6f6; padding: 4px; }
pre#status.bad { color: #b00020; } pre#status.good { color: #176b1f; }
.note { color: #666; font-size: 0.9em; }
section.summary { background: #f7f8fb; border: 1px solid #d8dbe4; border-radius: 6px;
                  padding: 0.3em 1em 0.8em; margin: 1em 0; }
section.summary h2 { border-bottom: none; margin-top: 0.8em; font-size: 1.15em; }
table.metrics td:last-child, table.headlines td:last-child { text-align: left; color: #444; }
table.index td { text-align: left; vertical-align: top; }
table.headlines td:nth-child(2), table.expectations td:first-child { text-align: left; }
</style>
)";
}

}  // namespace testbed::runner
