#pragma once
// Small pieces shared by the report pages: escaping and the style sheet.

#include <sstream>
#include <string>
#include <vector>

namespace testbed::runner {

/// `text` with &, <, > and " escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& text);

/// A table of `columns` and `rows` (cells escaped); a cell "ok" is styled as
/// met, one starting with "MISSED" as missed.
void HtmlTable(const std::vector<std::string>& columns,
               const std::vector<std::vector<std::string>>& rows, std::ostringstream& os,
               const std::string& css_class = "");

/// The pages' <style> element.
const char* HtmlStyle();

}  // namespace testbed::runner
