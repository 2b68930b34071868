#pragma once
// Moving median with k-sigma outlier rejection (seed 004 §4: "a median filter
// which discards a measurement if it is more than a number of standard
// deviations away from the median", σ from Table 4.1). The window holds the
// raw history — every sample, accepted or not — so the median it judges
// against follows the signal: a filter whose window keeps only accepted
// samples locks a coordinate out for good once the signal has moved more than
// k·σ away from the frozen median (a step, or a ramp faster than the window
// can follow). Discarding means the sample is not passed on; it still counts
// for the median. Allocation-free after construction.

#include <string>
#include <vector>

namespace testbed::control {

class MovingMedianRejector {
 public:
  struct Options {
    int window = 25;        ///< samples in the moving window (odd is customary), ≥ 1
    double k_sigma = 10.0;  ///< reject when |x − median| > k_sigma · sigma; ≤ 0 disables rejection
    double sigma = 1.0;  ///< standard deviation of the measurement (its unit), > 0

    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument if the options are invalid.
  explicit MovingMedianRejector(Options options);

  /// Enters a raw sample into the window and returns whether it lies within
  /// k·σ of the median of the window including it (always true for k ≤ 0).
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
