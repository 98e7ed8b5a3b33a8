// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>

#include "mock_backend.h"
#include "tamp/inference.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

SymbolicState hampered() {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    b.addItem("b1", "table-1", {0.1, 0, 0.8});
    b.addItem("b2", "table-1", {-0.1, 0, 0.8});
    b.addItem("far", "table-2", {3, 0, 0.8});
    return buildSymbolicState(b.snapshot()).value();
}

const ActionCall kPickC{"pick", {"c", "table-1", "robot", "c_pos", "up_pos", "initial_base_pos"}};
const ActionCall kPlaceC{"place", {"c", "table-2", "robot", "p0", "up_pos", "ik_base"}};

TEST(Inference, PickCollidingWithItemsLearnsBlocksAndSamplesPlacePositions) {
    auto s = hampered();
    auto inf =
        inferFromFailure(kPickC, {FailureKind::IkCollidesWithItems, "", {"b1", "b2"}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_EQ(inf.learned.size(), 2u);
    EXPECT_EQ(inf.learned[0].toString(), "(block b1 c b1_pos c_pos)");
    EXPECT_EQ(inf.learned[1].toString(), "(block b2 c b2_pos c_pos)");
    ASSERT_EQ(inf.samples.size(), 4u);
    for (std::size_t i = 0; i < inf.samples.size(); ++i) {
        EXPECT_EQ(inf.samples[i].kind, SampleRequest::Kind::PlacePosition);
        EXPECT_EQ(inf.samples[i].support, i % 2 == 0 ? "table-1" : "table-2");
    }
    EXPECT_EQ(inf.samples[0].item, "b1");
    EXPECT_FALSE(inf.doubleBlocking);
}

TEST(Inference, CollisionWithAnItemElsewhereMovesTheBase) {
    auto s = hampered();
    auto inf = inferFromFailure(kPickC, {FailureKind::IkCollidesWithItems, "", {"far"}}, s, {});
    EXPECT_TRUE(inf.learned.size() == 1 && !inf.learned[0].positive);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_close_to table-1 initial_base_pos))");
}

TEST(Inference, ReferenceCollisionRulesOutTheBasePose) {
    auto s = hampered();
    auto inf = inferFromFailure(kPickC, {FailureKind::IkCollidesWithReference, "", {}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_EQ(inf.learned.size(), 1u);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_close_to table-1 initial_base_pos))");
    ASSERT_EQ(inf.samples.size(), 1u);
    EXPECT_EQ(inf.samples[0], (SampleRequest{SampleRequest::Kind::BasePose, "table-1", {}}));
}

TEST(Inference, PickHittingTheReferenceFromManyBasePosesGivesUp) {
    auto s = hampered();
    InferenceMemory m;
    m.referenceBases["c"] = kMaxReferenceBases - 2;
    auto inf = inferFromFailure(kPickC, {FailureKind::IkCollidesWithReference, "", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    m.referenceBases["c"] = kMaxReferenceBases - 1;
    inf = inferFromFailure(kPickC, {FailureKind::IkCollidesWithReference, "", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::GaveUp);
    EXPECT_NE(inf.reason.find("collides with table-1"), std::string::npos) << inf.reason;
}

TEST(Inference, PlaceCollidingWithItemsLearnsBlocksAndRetiresTheSpot) {
    auto s = hampered();
    auto inf = inferFromFailure(kPlaceC, {FailureKind::IkCollidesWithItems, "", {"far"}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_EQ(inf.learned.size(), 2u);
    EXPECT_EQ(inf.learned[0].toString(), "(block far c far_pos p0)");
    EXPECT_EQ(inf.learned[1].toString(), "(not (free_pos table-2 p0))");
    // A new position for the blocker (on its support and the least occupied other one),
    // one for the held item.
    EXPECT_EQ(inf.samples.size(), 3u);
    EXPECT_NE(std::find(inf.samples.begin(), inf.samples.end(),
                        SampleRequest{SampleRequest::Kind::PlacePosition, "table-2", "c"}),
              inf.samples.end());
}

TEST(Inference, PlaceHittingTheReferenceTriesOtherSpotsFirst) {
    auto s = hampered();
    InferenceMemory m;
    auto inf = inferFromFailure(kPlaceC, {FailureKind::IkCollidesWithReference, "", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::RetryPlace);
    ASSERT_EQ(inf.samples.size(), 1u);
    EXPECT_EQ(inf.samples[0], (SampleRequest{SampleRequest::Kind::PlacePosition, "table-2", "c"}));
    EXPECT_TRUE(inf.learned.empty());
    m.placeRetries = kMaxPlaceRetries;
    inf = inferFromFailure(kPlaceC, {FailureKind::IkCollidesWithReference, "", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_EQ(inf.learned.size(), 1u);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_close_to table-2 ik_base))");
}

TEST(Inference, PlaceWithoutIkRetriesTenTimesThenMovesTheBase) {
    auto s = hampered();
    InferenceMemory m;
    for (int i = 0; i < kMaxPlaceRetries; ++i) {
        m.placeRetries = i;
        auto inf = inferFromFailure(kPlaceC, {FailureKind::NoIk, "", {}}, s, m);
        EXPECT_EQ(inf.verdict, Verdict::RetryPlace) << i;
        ASSERT_EQ(inf.samples.size(), 1u);
        EXPECT_EQ(inf.samples[0].support, "table-2");
        EXPECT_TRUE(inf.learned.empty());
    }
    m.placeRetries = kMaxPlaceRetries;
    auto inf = inferFromFailure(kPlaceC, {FailureKind::NoIk, "", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_EQ(inf.learned.size(), 1u);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_close_to table-2 ik_base))");
}

TEST(Inference, NoIkFromManyBasePosesGivesUp) {
    auto s = hampered();
    InferenceMemory m;
    m.noIkBases["c"] = kMaxNoIkBases - 1;
    auto inf = inferFromFailure(kPickC, {FailureKind::NoIk, "out of reach", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::GaveUp);
    EXPECT_NE(inf.reason.find("no IK solution to grasp c"), std::string::npos) << inf.reason;
}

// --max-base-poses raises every base-pose limit.
TEST(Inference, TheBasePoseLimitCanBeRaised) {
    auto s = hampered();
    InferenceMemory m;
    m.maxBasePoses = 20;
    m.noIkBases["c"] = kMaxNoIkBases - 1;
    auto inf = inferFromFailure(kPickC, {FailureKind::NoIk, "out of reach", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    m.noIkBases["c"] = 19;
    inf = inferFromFailure(kPickC, {FailureKind::NoIk, "out of reach", {}}, s, m);
    EXPECT_EQ(inf.verdict, Verdict::GaveUp);
    EXPECT_NE(inf.reason.find("the limit is 20 base poses"), std::string::npos) << inf.reason;
}

TEST(Inference, MoveBaseWithoutPathFalsifiesBasePath) {
    auto s = hampered();
    ASSERT_TRUE(s.addBasePos("b7", {{1, 1, 0}, "table-2"}));
    auto inf = inferFromFailure({"move_base", {"initial_base_pos", "b7"}},
                                {FailureKind::NoBasePath, "", {}}, s, {});
    ASSERT_EQ(inf.learned.size(), 1u);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_path initial_base_pos b7))");
    ASSERT_EQ(inf.samples.size(), 1u);
    EXPECT_EQ(inf.samples[0].support, "table-2");
}

TEST(Inference, ArmPathFailureAfterTheWorldChangedIsUnsolvable) {
    auto s = hampered();
    auto inf =
        inferFromFailure(kPickC, {FailureKind::NoArmPath, "RRTConnect timed out", {}, true}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Unsolvable);
    EXPECT_NE(inf.reason.find("RRTConnect"), std::string::npos);
    auto arm = inferFromFailure({"move_arm", {"up_pos", "up_pos"}},
                                {FailureKind::NoArmPath, "", {}}, s, {});
    EXPECT_EQ(arm.verdict, Verdict::Unsolvable);
}

TEST(Inference, ArmPathFailureBeforeAnythingMovedTriesAnotherBaseUpToTheLimit) {
    auto s = hampered();
    const ActionFailure noPath{FailureKind::NoArmPath, "RRTConnect timed out", {}};
    InferenceMemory memory;
    for (int k = 0; k + 1 < kMaxArmPathBases; ++k) {
        auto inf = inferFromFailure(kPickC, noPath, s, memory);
        ASSERT_EQ(inf.verdict, Verdict::Replan) << k;
        ASSERT_EQ(inf.learned.size(), 1u);
        EXPECT_FALSE(inf.learned[0].positive);
        EXPECT_EQ(inf.learned[0].predicate, "base_close_to");
        ASSERT_EQ(inf.samples.size(), 1u);
        EXPECT_EQ(inf.samples[0].kind, SampleRequest::Kind::BasePose);
        ++memory.armPathBases["c"];
    }
    auto last = inferFromFailure(kPickC, noPath, s, memory);
    EXPECT_EQ(last.verdict, Verdict::GaveUp);
    EXPECT_NE(last.reason.find("base poses"), std::string::npos) << last.reason;
}

TEST(Inference, ArmPathFailureWhilePlacingTriesAnotherSpotFirst) {
    auto s = hampered();
    auto inf = inferFromFailure(kPlaceC, {FailureKind::NoArmPath, "no path", {}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::RetryPlace);
    ASSERT_EQ(inf.samples.size(), 1u);
    EXPECT_EQ(inf.samples[0].kind, SampleRequest::Kind::PlacePosition);
    EXPECT_EQ(inf.samples[0].support, "table-2");
    InferenceMemory spent;
    spent.placeRetries = kMaxPlaceReferenceRetries;
    auto after = inferFromFailure(kPlaceC, {FailureKind::NoArmPath, "no path", {}}, s, spent);
    EXPECT_EQ(after.verdict, Verdict::Replan);
    ASSERT_EQ(after.learned.size(), 1u);
    EXPECT_EQ(after.learned[0].toString(), "(not (base_close_to table-2 ik_base))");
}

TEST(Inference, DoubleBlockingMovesTheBaseInsteadOfLearningTheMutualFact) {
    auto s = hampered();
    s.set({"block", {"b1", "c", "b1_pos", "c_pos"}}, true); // b1 blocks c
    ActionCall pickB1{"pick", {"b1", "table-1", "robot", "b1_pos", "up_pos", "ik_base"}};
    auto inf = inferFromFailure(pickB1, {FailureKind::IkCollidesWithItems, "", {"c"}}, s, {});
    EXPECT_TRUE(inf.doubleBlocking);
    EXPECT_FALSE(inf.clearBlocks);
    ASSERT_EQ(inf.learned.size(), 1u);
    EXPECT_EQ(inf.learned[0].toString(), "(not (base_close_to table-1 ik_base))");
    // After repeated double blocking, the thesis's restart: every block fact is cleared.
    InferenceMemory m;
    m.doubleBlocks = kMaxDoubleBlocks - 1;
    auto restart = inferFromFailure(pickB1, {FailureKind::IkCollidesWithItems, "", {"c"}}, s, m);
    EXPECT_TRUE(restart.clearBlocks);
    applyInference(restart, s);
    EXPECT_TRUE(s.blockFacts().empty());
}

TEST(Inference, NoPlanSamplesRoomForEveryGoalItem) {
    auto s = hampered();
    std::vector<Atom> goal{{"attached_to", {"c", "table-2"}},
                           {"attached_to", {"b1", "table-2"}},
                           {"attached_to", {"far", "table-2"}}}; // already holds
    auto req = inferFromNoPlan(s, goal);
    int onT2 = 0, onT1 = 0, bases = 0;
    for (const auto& r : req) {
        if (r.kind == SampleRequest::Kind::BasePose)
            ++bases;
        else if (r.support == "table-2")
            ++onT2;
        else if (r.support == "table-1")
            ++onT1;
    }
    EXPECT_EQ(onT2, 2);
    EXPECT_EQ(onT1, 1);
    EXPECT_EQ(bases, 0); // base_close_to still true everywhere
    // Once every base pose is ruled out for table-1, a new one is asked for.
    s.set({"base_close_to", {"table-1", "initial_base_pos"}}, false);
    s.set({"base_close_to", {"table-1", "ik_base"}}, false);
    req = inferFromNoPlan(s, goal);
    EXPECT_NE(std::find(req.begin(), req.end(),
                        SampleRequest{SampleRequest::Kind::BasePose, "table-1", {}}),
              req.end());
}

} // namespace
} // namespace ts::tamp
