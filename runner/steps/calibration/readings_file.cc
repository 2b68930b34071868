#include "runner/steps/calibration/readings_file.h"

#include <filesystem>

#include "runner/report/report.h"
#include "runner/run/run_context.h"

namespace testbed::runner {

std::string WriteStepReadingsFile(RunContext& context, const std::string& step,
                                  const std::string& text) {
  if (context.output_dir().empty()) return "";
  const std::filesystem::path dir = std::filesystem::path(context.output_dir()) / "readings";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (step + ".csv")).string();
  WriteFileAtomically(path, text);
  return path;
}

}  // namespace testbed::runner
