#include "runner/run/random_streams.h"

namespace testbed::runner {
namespace {

std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t StreamSeed(std::uint64_t run_seed, std::string_view name) {
  // Two rounds so that neighbouring run seeds and similar names both spread.
  return SplitMix64(SplitMix64(run_seed) ^ Fnv1a64(name));
}

std::mt19937_64& RandomStreams::Stream(const std::string& name) {
  auto it = streams_.find(name);
  if (it == streams_.end())
    it = streams_.emplace(name, std::mt19937_64(StreamSeed(run_seed_, name))).first;
  return it->second;
}

}  // namespace testbed::runner
