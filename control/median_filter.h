#pragma once
// Moving median with k-sigma outlier rejection (seed 004 §4: "a median filter
// which discards a measurement if it is more than a number of standard
// deviations away from the median", σ from Table 4.1). Allocation-free after
// construction.

#include <string>
#include <vector>

namespace testbed::control {

class MovingMedianRejector {
 public:
  struct Options {
    int window = 25;        ///< samples in the moving window (odd is customary), ≥ 1
    double k_sigma = 10.0;  ///< reject when |x − median| > k_sigma · sigma; ≤ 0 disables rejection
    double sigma = 1.0;  ///< standard deviation of the measurement (its unit), > 0
    /// true: a rejected sample is discarded, so the window holds accepted
    /// samples only and the median is that of the filter's own output (the
    /// thesis's "discards a measurement"; a too small k then delays a moving
    /// signal, §4.3). false: every raw sample enters the window.
    bool window_of_accepted = true;

    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument if the options are invalid.
  explicit MovingMedianRejector(Options options);

  /// Tests a raw sample against the median and returns whether it lies within
  /// k·σ of it. With window_of_accepted the median is that of the window
  /// before the sample (the first sample is always accepted) and only an
  /// accepted sample enters the window; otherwise every sample enters and
  /// the median is that of the window including it.
  bool Push(double x);
  /// Median of the current window (0 before the first sample).
  double median() const { return median_; }
  int size() const { return count_; }
  void Reset();

 private:
  void Insert(double x);
  void UpdateMedian();

  Options options_;
  std::vector<double> ring_;
  std::vector<double> scratch_;
  int count_ = 0;
  int next_ = 0;
  double median_ = 0.0;
};

}  // namespace testbed::control
