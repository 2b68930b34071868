#include "control/median_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::control {

bool MovingMedianRejector::Options::IsValid(std::string* why) const {
  if (window < 1) {
    *why = "window must be >= 1, got " + std::to_string(window);
    return false;
  }
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    *why = "sigma must be positive, got " + std::to_string(sigma);
    return false;
  }
  if (!std::isfinite(k_sigma)) {
    *why = "k_sigma must be finite";
    return false;
  }
  return true;
}

MovingMedianRejector::MovingMedianRejector(Options options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("MovingMedianRejector: " + why);
  ring_.assign(static_cast<size_t>(options_.window), 0.0);
  scratch_.assign(static_cast<size_t>(options_.window), 0.0);
}

void MovingMedianRejector::Reset() {
  count_ = 0;
  next_ = 0;
  median_ = 0.0;
}

void MovingMedianRejector::UpdateMedian() {
  std::copy(ring_.begin(), ring_.begin() + count_, scratch_.begin());
  const auto mid = scratch_.begin() + count_ / 2;
  std::nth_element(scratch_.begin(), mid, scratch_.begin() + count_);
  if (count_ % 2 == 1) {
    median_ = *mid;
  } else {
    // Even count: mean of the two middle order statistics.
    const double upper = *mid;
    const double lower = *std::max_element(scratch_.begin(), mid);
    median_ = 0.5 * (lower + upper);
  }
}

void MovingMedianRejector::Insert(double x) {
  ring_[static_cast<size_t>(next_)] = x;
  next_ = (next_ + 1) % options_.window;
  count_ = std::min(count_ + 1, options_.window);
  UpdateMedian();
}

bool MovingMedianRejector::Push(double x) {
  // Every raw sample enters the window, accepted or not (see the header).
  Insert(x);
  if (options_.k_sigma <= 0.0) return true;
  return std::abs(x - median_) <= options_.k_sigma * options_.sigma;
}

}  // namespace testbed::control
