#include "runner/scenario/identifiers.h"

namespace testbed::runner {
namespace {

bool IsLower(char c) { return c >= 'a' && c <= 'z'; }
bool IsLetter(char c) { return IsLower(c) || (c >= 'A' && c <= 'Z'); }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool IsPlainName(std::string_view text) {
  if (text.empty() || text.size() > kMaxNameLength || !IsLetter(text.front())) return false;
  for (const char c : text) {
    if (!IsLetter(c) && !IsDigit(c) && c != '_' && c != '-') return false;
  }
  return true;
}

bool IsMetricName(std::string_view text) {
  if (text.empty() || text.size() > kMaxNameLength || !IsLower(text.front())) return false;
  for (const char c : text) {
    if (!IsLower(c) && !IsDigit(c) && c != '_') return false;
  }
  return true;
}

}  // namespace testbed::runner
