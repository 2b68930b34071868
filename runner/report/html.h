#pragma once
// Small pieces shared by the report pages: escaping and the style sheet.

#include <string>

namespace testbed::runner {

/// `text` with &, <, > and " escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& text);

/// The pages' <style> element.
const char* HtmlStyle();

}  // namespace testbed::runner
