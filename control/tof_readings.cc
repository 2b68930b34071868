#include "control/tof_readings.h"

#include <optional>
#include <sstream>

#include "models/description/readings_csv.h"

namespace testbed::control {
namespace {

namespace csv = models::readings_csv;

const char* StatusName(TofSample::Status s) {
  switch (s) {
    case TofSample::Status::kOk:
      return "ok";
    case TofSample::Status::kNoTarget:
      return "no_target";
    case TofSample::Status::kDisconnected:
      break;
  }
  return "disconnected";
}

}  // namespace

std::string FormatTofReadings(const std::vector<TofReadingRow>& rows) {
  std::string out =
      "# testbed tof readings, format 1\n"
      "# received_s: the control tick that first saw the sample (s); sensor: 0-6;\n"
      "# stamp_s: when it was taken (s); range_m: reported range (m); status: ok, no_target,\n"
      "# disconnected\n"
      "received_s,sensor,stamp_s,range_m,status\n";
  for (const TofReadingRow& r : rows) {
    out.append(csv::Number(r.received_s))
        .append(",")
        .append(std::to_string(r.sensor))
        .append(",")
        .append(csv::Number(r.sample.stamp_s))
        .append(",")
        .append(csv::Number(r.sample.range_m))
        .append(",")
        .append(StatusName(r.sample.status))
        .append("\n");
  }
  return out;
}

std::vector<TofReadingRow> ParseTofReadings(const std::string& text, const std::string& source,
                                            int num_sensors) {
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::optional<csv::Header> header;
  size_t received = 0, sensor = 0, stamp = 0, range = 0, status = 0;
  std::vector<TofReadingRow> out;
  while (std::getline(in, line)) {
    ++line_number;
    if (csv::IsCommentOrBlank(line)) continue;
    std::vector<std::string> cells = csv::SplitCommas(line);
    if (!header) {
      header.emplace(std::move(cells), line_number, source,
                     "received_s, sensor, stamp_s, range_m, status", 0);
      received = header->Need("received_s");
      sensor = header->Need("sensor");
      stamp = header->Need("stamp_s");
      range = header->Need("range_m");
      status = header->Need("status");
      continue;
    }
    header->CheckRow(cells, line_number);
    TofReadingRow r;
    r.received_s = csv::ParseNumber(cells[received], "received_s", source, line_number);
    r.sensor = static_cast<int>(
        csv::ParseInteger(cells[sensor], "sensor", 0, num_sensors - 1, source, line_number));
    r.sample.stamp_s = csv::ParseNumber(cells[stamp], "stamp_s", source, line_number);
    r.sample.range_m = csv::ParseNumber(cells[range], "range_m", source, line_number);
    const std::string& s = cells[status];
    if (s == "ok") {
      r.sample.status = TofSample::Status::kOk;
    } else if (s == "no_target") {
      r.sample.status = TofSample::Status::kNoTarget;
    } else if (s == "disconnected") {
      r.sample.status = TofSample::Status::kDisconnected;
    } else {
      csv::Fail(source, line_number,
                "status: expected ok, no_target or disconnected, got '" + s + "'");
    }
    out.push_back(r);
  }
  if (!header) csv::Fail(source, line_number, "no header line (received_s,sensor,...)");
  return out;
}

}  // namespace testbed::control
