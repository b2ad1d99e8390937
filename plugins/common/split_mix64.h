#pragma once
// SplitMix64: a tiny seedable generator that gives the same sequence on every platform (std distributions
// do not), one instance per call, so plugins running on several threads never share state.
#include <cstddef>
#include <cstdint>

namespace lb::plugin {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }

 private:
  uint64_t state_;
};

}  // namespace lb::plugin
