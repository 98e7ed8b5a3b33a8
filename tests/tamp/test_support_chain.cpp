// SPDX-License-Identifier: Apache-2.0
// Deep support chains (issue 19, item 3): a stack of thousands of boxes, each on the previous
// one. The one-pass queries must give what the per-item queries give, and inference must
// stop when its deadline does.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/cancel.h"
#include "tamp/inference.h"
#include "tamp/symbolic_state.h"

namespace ts::tamp {
namespace {

/// table, b0 on the table, b1 on b0, ... b(n-1) on b(n-2); every box is a support.
SymbolicState stack(int n) {
    SymbolicState s;
    EXPECT_TRUE(s.addItem("table", false, true));
    for (int i = 0; i < n; ++i)
        EXPECT_TRUE(s.addItem("b" + std::to_string(i), true, true));
    EXPECT_TRUE(s.addArm("robot"));
    for (int i = 0; i < n; ++i) {
        const std::string box = "b" + std::to_string(i);
        const std::string below = i == 0 ? "table" : "b" + std::to_string(i - 1);
        EXPECT_TRUE(s.addArmPos(box + "_pos", ArmPosInfo{below, {}, 0.0, false, ""}));
        s.set({"attached_to", {box, below}}, true);
        s.set({"obj_at", {box, box + "_pos"}}, true);
    }
    return s;
}

TEST(SupportChain, OnePassQueriesMatchThePerItemOnes) {
    const SymbolicState s = stack(2000);
    const auto bySupport = s.itemsBySupport();
    EXPECT_EQ(bySupport.size(), 2000u); // the table and b0 .. b1998 hold one box each
    for (const std::string& sup :
         {std::string("table"), std::string("b0"), std::string("b1234"), std::string("b1999")}) {
        const auto it = bySupport.find(sup);
        const auto expected = s.itemsOn(sup);
        if (expected.empty()) {
            EXPECT_EQ(it, bySupport.end()) << sup;
        } else {
            ASSERT_NE(it, bySupport.end()) << sup;
            EXPECT_EQ(it->second, expected) << sup;
        }
    }
    EXPECT_EQ(s.supportOf("b1234"), "b1233");
    EXPECT_EQ(s.positionOf("b1234"), "b1234_pos");
    EXPECT_EQ(s.supportOf("nothing"), "");
}

TEST(SupportChain, FreePositionsKeepTheOrderPositionsWereAdded) {
    SymbolicState s;
    ASSERT_TRUE(s.addItem("t", false, true));
    // Added out of name order: the answer follows the order of addition, as before.
    for (const char* p : {"zeta", "alpha", "mid"}) {
        ASSERT_TRUE(s.addArmPos(p, ArmPosInfo{"t", {}, 0.0, false, ""}));
        s.set({"free_pos", {"t", p}}, true);
    }
    s.set({"free_pos", {"t", "alpha"}}, false);
    EXPECT_EQ(s.freePositions("t"), (std::vector<std::string>{"zeta", "mid"}));
    EXPECT_TRUE(s.freePositions("other").empty());
}

TEST(SupportChain, NoPlanInferenceOnADeepStackAndItsDeadline) {
    const SymbolicState s = stack(5000);
    const std::vector<Atom> goal{{"attached_to", {"b4999", "table"}}};
    // Before the support index this was supports x items x facts: minutes for 5000 boxes.
    const auto all = inferFromNoPlan(s, goal);
    std::size_t places = 0;
    for (const auto& r : all)
        places += r.kind == SampleRequest::Kind::PlacePosition;
    EXPECT_EQ(places, 5001u); // one per support (the table wants b4999)
    EXPECT_EQ(all.front().support, "table");
    EXPECT_EQ(all.front().item, "b4999");
    // A cancelled deadline stops the loop at once.
    core::CancelSource cancel;
    cancel.cancel();
    EXPECT_TRUE(inferFromNoPlan(s, goal, core::Deadline(0.0, cancel.token())).empty());
}

} // namespace
} // namespace ts::tamp
