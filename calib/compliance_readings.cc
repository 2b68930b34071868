#include "calib/compliance_readings.h"

#include <optional>
#include <sstream>

#include "models/description/readings_csv.h"
#include "calib/tracker_readings.h"

namespace testbed::calib {

using models::readings_csv::Fail;

std::string FormatComplianceReadings(const ComplianceReadings& readings) {
  std::string out =
      "# testbed compliance readings, format 1\n"
      "# set: identification or validation; payload: the payload mounted (0-based);\n"
      "# pose: robot pose index; reflector: reflector site (0-based, the description's order);\n"
      "# q<i>_rad: joint encoders (rad, chain order); x_m, y_m, z_m: point in the tracker frame "
      "(m)\n";
  // The tracker readings of both sets, poses numbered over the whole file,
  // with the two columns in front.
  std::vector<PoseMeasurement> all = readings.identification;
  all.insert(all.end(), readings.validation.begin(), readings.validation.end());
  std::istringstream rows(FormatTrackerReadings(all));
  std::string line;
  size_t pose = 0, row_in_pose = 0;
  bool header = true;
  while (std::getline(rows, line)) {
    if (models::readings_csv::IsCommentOrBlank(line)) continue;
    if (header) {
      out.append("set,payload,").append(line).append("\n");
      header = false;
      continue;
    }
    const bool identification = pose < readings.identification.size();
    out.append(identification ? "identification," : "validation,")
        .append(std::to_string(identification ? readings.payload_of[pose] : 0))
        .append(",")
        .append(line)
        .append("\n");
    if (++row_in_pose == all[pose].reflectors.size()) {
      ++pose;
      row_in_pose = 0;
    }
  }
  return out;
}

ComplianceReadings ParseComplianceReadings(const std::string& text, const std::string& source,
                                           int num_joints, int num_reflectors, int num_payloads) {
  // Each set is read by the tracker readings parser, the other set's rows
  // blanked so that line numbers stay the file's.
  std::istringstream in(text);
  std::string line, identification_text, validation_text;
  std::optional<models::readings_csv::Header> header;
  size_t set_column = 0, payload_column = 0, pose_column = 0;
  std::vector<int> payload_of;
  long last_pose = 0;
  std::string last_set;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (models::readings_csv::IsCommentOrBlank(line)) {
      identification_text += "#\n";
      validation_text += "#\n";
      continue;
    }
    const std::vector<std::string> cells = models::readings_csv::SplitCommas(line);
    if (!header) {
      header.emplace(
          cells, line_number, source,
          models::readings_csv::PointColumns("set, payload, pose, reflector", num_joints),
          num_joints);
      set_column = header->Need("set");
      payload_column = header->Need("payload");
      pose_column = header->Need("pose");
      identification_text += line + "\n";
      validation_text += line + "\n";
      continue;
    }
    header->CheckRow(cells, line_number);
    const std::string& set = cells[set_column];
    if (set != "identification" && set != "validation") {
      Fail(source, line_number, "set: expected identification or validation, got '" + set + "'");
    }
    const bool identification = set == "identification";
    const long payload = models::readings_csv::ParseInteger(cells[payload_column], "payload", 0,
                                                            identification ? num_payloads - 1 : 0,
                                                            source, line_number);
    const long pose = models::readings_csv::ParseInteger(
        cells[pose_column], "pose", -1000000000000000L, 1000000000000000L, source, line_number);
    const bool new_pose = last_set.empty() || pose != last_pose;
    if (!new_pose && set != last_set) {
      Fail(source, line_number, "pose " + std::to_string(pose) + ": rows of one pose in both sets");
    }
    if (identification && new_pose) {
      payload_of.push_back(static_cast<int>(payload));
    } else if (identification && payload != payload_of.back()) {
      Fail(source, line_number,
           "pose " + std::to_string(pose) + ": the payload differs from the pose's first row");
    }
    last_pose = pose;
    last_set = set;
    (identification ? identification_text : validation_text) += line + "\n";
    (identification ? validation_text : identification_text) += "#\n";
  }
  if (!header) Fail(source, line_number, "no header line (set,payload,pose,reflector,...)");
  ComplianceReadings out;
  out.identification =
      ParseTrackerReadings(identification_text, source, num_joints, num_reflectors);
  out.validation = ParseTrackerReadings(validation_text, source, num_joints, num_reflectors);
  out.payload_of = std::move(payload_of);
  if (out.payload_of.size() != out.identification.size()) {
    Fail(source, line_number, "a pose's identification rows are not consecutive");
  }
  return out;
}

}  // namespace testbed::calib
