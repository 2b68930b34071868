#pragma once
// Named random streams: every consumer of randomness (a world feature, a
// step, a sub-task of a step) draws from its own engine, seeded from the run's
// seed and the stream's name. Adding, removing or reordering one consumer
// therefore leaves every other consumer's draws unchanged.

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <string_view>

namespace testbed::runner {

/// The seed of stream `name` in a run seeded with `run_seed`: SplitMix64 of
/// the run seed mixed with a 64-bit FNV-1a hash of the name. Stable across
/// platforms and releases (it is part of what makes a report reproducible).
std::uint64_t StreamSeed(std::uint64_t run_seed, std::string_view name);

class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t run_seed) : run_seed_(run_seed) {}

  std::uint64_t run_seed() const { return run_seed_; }
  /// The engine of stream `name`, created on first use; later calls with the
  /// same name continue the same sequence.
  std::mt19937_64& Stream(const std::string& name);

 private:
  std::uint64_t run_seed_;
  std::map<std::string, std::mt19937_64, std::less<>> streams_;
};

}  // namespace testbed::runner
