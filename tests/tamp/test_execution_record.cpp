// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>

#include "core/text_file.h"
#include "mock_backend.h"
#include "tamp/execution_record.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

TEST(ExecutionRecord, JsonRoundTripOfARealRun) {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    b.addItem("b1", "table-1", {0.1, 0, 0.8});
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1"}}});
    b.script.push_back({"pick", "", {FailureKind::IkCollidesWithReference, "", {}}});
    test::BruteForcePlanner p;
    SolveOptions o;
    o.goal = {{"attached_to", {"c", "table-2"}}};
    o.seed = 3;
    o.worldName = "hampered \"mini\".xml";
    auto r = solve(b, p, "(define (domain tiago))", o);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    const ExecutionRecord& rec = r.record;
    ASSERT_FALSE(rec.trajectories.empty());

    auto path = (std::filesystem::temp_directory_path() / "tamp_record_test.json").string();
    ASSERT_TRUE(rec.write(path));
    auto back = ExecutionRecord::read(path);
    ASSERT_TRUE(back) << back.error().format();
    EXPECT_EQ(back->toJson(), rec.toJson());
    EXPECT_EQ(back->world, o.worldName);
    EXPECT_EQ(back->status, SolveStatus::Solved);
    EXPECT_EQ(back->iterations.size(), rec.iterations.size());
    EXPECT_EQ(back->iterations.back().problemText, rec.iterations.back().problemText);
    EXPECT_EQ(back->trajectories.back().arm.points, rec.trajectories.back().arm.points);
    EXPECT_EQ(back->executedPlan, rec.executedPlan);
    std::filesystem::remove(path);
}

TEST(ExecutionRecord, RejectsForeignAndInconsistentFiles) {
    EXPECT_FALSE(ExecutionRecord::fromJson(core::parseJson(R"({"format": "other"})").value()));
    auto bad = core::parseJson(R"J({"format": "tamp-studio.execution-record", "version": 1,
        "trajectories": [{"action": "(pick)", "base": {"times": [0, 1], "poses": [[0,0,0]]}}]})J");
    ASSERT_TRUE(bad);
    auto r = ExecutionRecord::fromJson(*bad);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("mismatched"), std::string::npos);
    auto path = (std::filesystem::temp_directory_path() / "tamp_record_bad.json").string();
    ASSERT_TRUE(core::writeFileAtomic(path, "{\n  \"format\": \n"));
    auto e = ExecutionRecord::read(path);
    ASSERT_FALSE(e);
    ASSERT_TRUE(e.error().location);
    EXPECT_EQ(e.error().location->line, 3);
    std::filesystem::remove(path);
}

TEST(ExecutionRecord, InvalidUtf8InNamesStillGivesAValidRecord) {
    ExecutionRecord rec;
    rec.world = "w\xFFrfel.xml";
    rec.goal = {"(attached_to cyl\xC3 table-2)"};
    rec.seed = 18446744073709551615ull;
    rec.status = SolveStatus::Unsolvable;
    rec.message = "unknown object 'cyl\xC3'";
    auto path = (std::filesystem::temp_directory_path() / "tamp_record_utf8.json").string();
    ASSERT_TRUE(rec.write(path)); // nlohmann's plain dump() would throw type_error 316
    auto text = core::readTextFile(path);
    ASSERT_TRUE(text);
    ASSERT_TRUE(core::parseJson(*text)) << *text;
    auto back = ExecutionRecord::read(path);
    ASSERT_TRUE(back) << back.error().format();
    EXPECT_EQ(back->world, "w\xEF\xBF\xBDrfel.xml"); // each bad byte became U+FFFD
    EXPECT_EQ(back->goal.at(0), "(attached_to cyl\xEF\xBF\xBD table-2)");
    EXPECT_EQ(back->seed, rec.seed);
    EXPECT_EQ(back->status, SolveStatus::Unsolvable);
    std::filesystem::remove(path);
}

TEST(ExecutionRecord, MembersOfAnotherTypeReadAsEmpty) {
    auto j = core::parseJson(R"J({"format": "tamp-studio.execution-record", "version": 1.0,
        "world": 7, "seed": "x", "goal": ["(a)", 3], "totals": {"iterations": 2.0, "ik": "y"},
        "initialBase": [1, 2], "iterations": {"index": 1}})J");
    ASSERT_TRUE(j) << j.error().format();
    auto r = ExecutionRecord::fromJson(*j);
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_EQ(r->world, "");
    EXPECT_EQ(r->seed, 0u);
    EXPECT_EQ(r->goal, (std::vector<std::string>{"(a)", ""}));
    EXPECT_EQ(r->totals.iterations, 2);
    EXPECT_EQ(r->totals.ik, 0.0);
    EXPECT_TRUE(r->iterations.empty());
}

} // namespace
} // namespace ts::tamp
