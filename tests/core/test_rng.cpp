// SPDX-License-Identifier: Apache-2.0
#include <array>
#include <cmath>
#include <cstdint>
#include <set>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace ts::core {
namespace {

TEST(Rng, SameSeedSameSequence) {
    Rng a(42), b(42);
    for (int i = 0; i < 1000; ++i)
        ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, DifferentSeedsDiffer) {
    Rng a(1), b(2);
    int same = 0;
    for (int i = 0; i < 100; ++i)
        same += a.next() == b.next();
    EXPECT_EQ(same, 0);
}

TEST(Rng, ForkIsIndependentOfParentDraws) {
    Rng parent(7);
    const Rng childBefore = parent.fork("rrt");
    for (int i = 0; i < 10; ++i)
        parent.next();
    Rng c1 = childBefore, c2 = parent.fork("rrt");
    for (int i = 0; i < 100; ++i)
        ASSERT_EQ(c1.next(), c2.next());
    Rng other = parent.fork("ik");
    EXPECT_NE(parent.fork("rrt").next(), other.next());
}

TEST(Rng, UniformAndBelowStayInRange) {
    Rng r(3);
    std::set<std::uint64_t> seen;
    for (int i = 0; i < 10000; ++i) {
        const double u = r.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        const auto k = r.below(7);
        ASSERT_LT(k, 7u);
        seen.insert(k);
    }
    EXPECT_EQ(seen.size(), 7u);
}

TEST(Rng, NormalHasUnitMoments) {
    Rng r(11);
    double sum = 0, sq = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        sum += x;
        sq += x * x;
    }
    const double mean = sum / n, var = sq / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 0.01);
    EXPECT_NEAR(var, 1.0, 0.02);
}

// Fixed reference values: the stream must not change across platforms or refactors, since
// stored seeds in world files are meant to reproduce runs. (xoshiro256** seeded through
// SplitMix64 from 0; a generator that returns a constant, or any other stream, fails here.)
TEST(Rng, StreamIsStable) {
    Rng r(0);
    EXPECT_EQ(r.next(), 0x99ec5f36cb75f2b4ull);
    EXPECT_EQ(r.next(), 0xbf6e1f784956452aull);
    EXPECT_EQ(r.next(), 0x1a5f849d4933e6e0ull);
}

// Properties any usable generator has and a constant (or stuck) one lacks: no value repeats
// in a short stream, and every output bit is set in about half of the draws.
TEST(Rng, DrawsDoNotRepeatAndEveryBitVaries) {
    for (const std::uint64_t seed : {0ull, 1ull, 42ull}) {
        Rng r(seed);
        std::set<std::uint64_t> seen;
        std::array<int, 64> ones{};
        const int n = 4096;
        for (int i = 0; i < n; ++i) {
            const std::uint64_t x = r.next();
            seen.insert(x);
            for (int b = 0; b < 64; ++b)
                ones[static_cast<std::size_t>(b)] += static_cast<int>((x >> b) & 1u);
        }
        EXPECT_EQ(seen.size(), static_cast<std::size_t>(n)) << "seed " << seed;
        for (int b = 0; b < 64; ++b) {
            // Binomial(4096, 1/2): sd 32; 6 sd either side.
            EXPECT_GT(ones[static_cast<std::size_t>(b)], n / 2 - 192) << "bit " << b;
            EXPECT_LT(ones[static_cast<std::size_t>(b)], n / 2 + 192) << "bit " << b;
        }
    }
}

TEST(Rng, UniformFillsTheUnitInterval) {
    Rng r(5);
    std::array<int, 10> bins{};
    const int n = 10000;
    for (int i = 0; i < n; ++i)
        ++bins[static_cast<std::size_t>(r.uniform01() * 10.0)];
    for (int b : bins) { // 1000 expected, sd ~30
        EXPECT_GT(b, 850);
        EXPECT_LT(b, 1150);
    }
}

} // namespace
} // namespace ts::core
