#include "models/description/element_names.h"

#include <cstdio>

namespace testbed::models {

const char* const kElementNameRule =
    "printable ASCII without spaces, quotes, '<', '>' or '&' (it names an MJCF and a URDF "
    "element)";

bool IsElementName(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte <= 0x20 || byte >= 0x7f || c == '"' || c == '\'' || c == '<' || c == '>' || c == '&') {
      return false;
    }
  }
  return true;
}

std::string QuotedName(const std::string& name) {
  std::string out = "'";
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char hex[5];
      std::snprintf(hex, sizeof(hex), "\\x%02x", byte);
      out += hex;
    }
  }
  return out + "'";
}

}  // namespace testbed::models
