// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/cancel.h"
#include "core/result.h"

namespace ts::core {
namespace {

Result<int> parsePositive(int x) {
    if (x <= 0) return fail(badInput("expected a positive number", {"f.pddl", 3, 7}));
    return x;
}

TEST(Error, FormatsLocationMessageAndContext) {
    auto r = parsePositive(-1);
    ASSERT_FALSE(r);
    Error e = r.error();
    e.within("in action pick").within("in domain tiago");
    EXPECT_EQ(e.format(),
              "f.pddl:3:7: error: expected a positive number (in domain tiago, in action pick)");
    EXPECT_EQ(e.code, ErrorCode::BadInput);
}

TEST(Error, LocationOmitsUnknownParts) {
    EXPECT_EQ((SourceLocation{"w.xml", 0, 0}).toString(), "w.xml");
    EXPECT_EQ((SourceLocation{"w.xml", 4, 0}).toString(), "w.xml:4");
}

TEST(Result, CarriesValue) {
    auto r = parsePositive(5);
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, 5);
}

TEST(Cancel, SourceCancelsTokens) {
    CancelSource source;
    CancelToken token = source.token();
    CancelToken copy = token;
    EXPECT_FALSE(token.cancelled());
    source.cancel();
    EXPECT_TRUE(token.cancelled());
    EXPECT_TRUE(copy.cancelled());
    EXPECT_FALSE(CancelToken{}.cancelled());
}

TEST(Cancel, DeadlineExpiresAndHonoursToken) {
    Deadline none;
    EXPECT_FALSE(none.stop());
    Deadline past(1e-9);
    while (!past.expired()) {
    }
    EXPECT_TRUE(past.stop());
    CancelSource s;
    Deadline d(100.0, s.token());
    EXPECT_FALSE(d.stop());
    s.cancel();
    EXPECT_TRUE(d.stop());
}

// A CPU-time deadline counts only the polling thread's work: sleeping (a loaded machine
// giving the thread no CPU) does not use it up, spinning does.
TEST(Cancel, ThreadCpuDeadlineCountsOnlyThisThreadsWork) {
    Deadline cpu = Deadline::threadCpu(0.02);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    EXPECT_FALSE(cpu.expired());
    EXPECT_LT(cpu.elapsed(), 0.02);
    while (!cpu.expired()) {
    }
    EXPECT_GE(cpu.elapsed(), 0.02);
    EXPECT_FALSE(Deadline::threadCpu(0.0).expired()); // no budget: never
    CancelSource s;
    Deadline c = Deadline::threadCpu(100.0, s.token());
    EXPECT_FALSE(c.stop());
    s.cancel();
    EXPECT_TRUE(c.stop());
}

} // namespace
} // namespace ts::core
