#pragma once
// Internal to the library (torch-free): the one implementation of the string hash and the 64-bit
// integer mixers that seeds, dataset ids, topology ids and the fixed encoder weights are derived
// from. Every value here is part of on-disk and cross-machine results (dataset files, the embedded
// default model, imported seeds): changing any constant or operation changes them all, so
// tests/cpp/test_core.cpp pins known values.
#include <cstdint>
#include <string_view>

namespace matgraph::core_detail {

/// The offset basis used since the first dataset: one digit short of FNV's 14695981039346656037
/// (a typo kept on purpose: dataset and topology ids depend on it).
inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;
/// splitmix64's increment (2^64 / golden ratio), also used to spread small seeds.
inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;
/// The two multipliers of splitmix64's output function.
inline constexpr std::uint64_t kMixMul1 = 0xBF58476D1CE4E5B9ull;
inline constexpr std::uint64_t kMixMul2 = 0x94D049BB133111EBull;

/// FNV-1a (64-bit) of the bytes of `s`, continuing from `h` (chain calls to hash several strings).
constexpr std::uint64_t fnv1a(std::string_view s, std::uint64_t h = kFnvOffset) {
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

/// splitmix64's output function (a bijective 64-bit finaliser).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * kMixMul1;
  z = (z ^ (z >> 27)) * kMixMul2;
  return z ^ (z >> 31);
}

/// splitmix64 of `x`: the value a splitmix64 generator in state `x` returns next.
constexpr std::uint64_t splitmix64(std::uint64_t x) { return mix64(x + kGoldenGamma); }

/// A well-mixed 64-bit value from two (boost's hash_combine of `b` into `a`, then mix64).
constexpr std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return mix64(a ^ (b + kGoldenGamma + (a << 6) + (a >> 2)));
}

/// A splitmix64 generator: a platform-independent stream of 64-bit values.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : s_(seed) {}
  constexpr std::uint64_t next() {
    s_ += kGoldenGamma;
    return mix64(s_);
  }
  /// A double in (0, 1) from the top 53 bits of next().
  constexpr double uniform() { return (static_cast<double>(next() >> 11) + 0.5) / 9007199254740992.0; }

 private:
  std::uint64_t s_;
};

}  // namespace matgraph::core_detail
