// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

namespace ts::core {

/// The engine's one random-number generator: xoshiro256** (Blackman & Vigna 2018), seeded
/// through SplitMix64. Identical sequences on every platform and standard library (unlike
/// std::uniform_*_distribution), so a seed reproduces a run exactly. Every random choice
/// in the engine draws from an Rng derived from the user's seed with fork().
class Rng {
public:
    using result_type = std::uint64_t;

    explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

    void reseed(std::uint64_t seed);

    /// An independent stream for a named consumer ("rrt", "ik", "sampler"): the same parent
    /// seed and label always give the same child, whatever else draws from the parent.
    [[nodiscard]] Rng fork(std::string_view label) const;

    std::uint64_t operator()() { return next(); }
    static constexpr std::uint64_t min() { return 0; }
    static constexpr std::uint64_t max() { return std::numeric_limits<std::uint64_t>::max(); }

    std::uint64_t next();
    /// Uniform in [0, 1).
    double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    /// Uniform integer in [0, n), n > 0, without modulo bias.
    std::uint64_t below(std::uint64_t n);
    /// Standard normal (Box–Muller, no cached second value: keeps streams simple).
    double normal();
    double normal(double mean, double stddev) { return mean + stddev * normal(); }

    [[nodiscard]] std::uint64_t seed() const { return seed_; }

private:
    std::uint64_t s_[4]{};
    std::uint64_t seed_ = 0;
};

} // namespace ts::core
