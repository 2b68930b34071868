#pragma once
// The real-robot figures of seed 002 (a KUKA KR5 sixx R650 measured with a
// laser tracker), printed beside the testbed's own: Table 3 (the circle
// point parameters, their average and σ over tests 2–6 and each test) and
// Table 4 (the pair-distance criterion, nominal vs circle point, per test).

namespace testbed::runner {

/// A row of Table 3 (mm or deg): "Avg. 2–6", "σ 2–6" and tests 1–6.
struct SeedTable3Row {
  const char* name;
  double avg, sigma;
  double tests[6];
};

/// The row named `name` ("d1", "theta2", "beta2", …), or nullptr.
const SeedTable3Row* FindSeedTable3Row(const char* name);

/// Table 4 of test `test` (1–6): nominal avg, max; circle point avg, max
/// (mm); improvement (%).
const double* SeedTable4(int test);

}  // namespace testbed::runner
