#include "models/description/text_file.h"

#include <filesystem>
#include <fstream>

namespace testbed::models {

bool IsRegularFile(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

bool ReadSmallTextFile(const std::string& path, std::string* text, std::string* why) {
  auto too_big = [&]() {
    *why = "the file has more than " + std::to_string(kMaxTextFileBytes) + " bytes";
    return false;
  };
  std::error_code size_error;
  if (std::filesystem::file_size(path, size_error) > kMaxTextFileBytes && !size_error)
    return too_big();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open the file";
    return false;
  }
  text->clear();
  char buffer[65536];
  // istream::read turns the stream buffer's exceptions into badbit.
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    text->append(buffer, static_cast<size_t>(in.gcount()));
    if (text->size() > kMaxTextFileBytes) return too_big();
  }
  if (in.bad() || !in.eof()) {
    *why = "cannot read the file";
    return false;
  }
  return true;
}

}  // namespace testbed::models
