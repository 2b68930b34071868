#pragma once
// The names a scenario gives (scenario, steps, objects, sensors, metrics) end
// up in metric keys, file names and MJCF, so they are kept plain and short.
// Checked by hand rather than with <regex>: std::regex_match recurses once
// per character and overflowed the stack on names of ~26,000 characters.

#include <cstddef>
#include <string_view>

namespace testbed::runner {

/// Longest name accepted: well inside a file name's 255 bytes.
inline constexpr std::size_t kMaxNameLength = 128;

/// [A-Za-z][A-Za-z0-9_-]*, at most kMaxNameLength characters.
bool IsPlainName(std::string_view text);
/// [a-z][a-z0-9_]*, at most kMaxNameLength characters (metric names).
bool IsMetricName(std::string_view text);

}  // namespace testbed::runner
