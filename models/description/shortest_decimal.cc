#include "models/description/shortest_decimal.h"

#include <charconv>
#include <stdexcept>

namespace testbed::models {

std::string ShortestDecimal(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number");
  return std::string(buffer, end);
}

}  // namespace testbed::models
