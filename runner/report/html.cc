#include "runner/report/html.h"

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
.strip img { width: 150px; margin: 2px; border: 1px solid #ccc; }
video { max-width: 100%; }
pre#status { background: #f6f6f6; padding: 4px; }
pre#status.bad { color: #b00020; } pre#status.good { color: #176b1f; }
.note { color: #666; font-size: 0.9em; }
</style>
)";
}

}  // namespace testbed::runner
