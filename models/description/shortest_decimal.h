#pragma once
// The shortest decimal that reads back (from_chars) as exactly the same
// double: what the description and URDF writers print, so that a written
// model reads back as the same chain.

#include <string>

namespace testbed::models {

std::string ShortestDecimal(double x);

}  // namespace testbed::models
