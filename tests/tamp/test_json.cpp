// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "tamp/json.h"

namespace ts::tamp {
namespace {

TEST(Json, RoundTripKeepsValuesAndOrder) {
    Json j;
    j.set("b", 1);
    j.set("a", Json::Array{1.5, -2.25e-7, true, nullptr, "x\"y\\z\n\t\x01"});
    j.set("nested", Json::Object{{"k", Json::array()}, {"o", Json::object()}});
    j.set("big", std::int64_t{9007199254740991});
    for (int indent : {-1, 0, 2}) {
        auto back = Json::parse(j.dump(indent));
        ASSERT_TRUE(back) << back.error().format();
        EXPECT_EQ(*back, j) << j.dump(indent);
    }
    EXPECT_EQ(j.members().front().first, "b");
    EXPECT_EQ(j["big"].asInt(), 9007199254740991);
}

TEST(Json, DoublesRoundTripExactly) {
    for (double d : {0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 123456.789}) {
        auto back = Json::parse(Json(d).dump());
        ASSERT_TRUE(back);
        EXPECT_EQ(back->asNumber(), d);
    }
}

TEST(Json, ParsesUnicodeEscapes) {
    auto j = Json::parse(R"(["\u00e9", "\ud83d\ude00", "\u0041"])");
    ASSERT_TRUE(j) << j.error().format();
    EXPECT_EQ(j->items()[0].asString(), "\xC3\xA9");
    EXPECT_EQ(j->items()[1].asString(), "\xF0\x9F\x98\x80");
    EXPECT_EQ(j->items()[2].asString(), "A");
}

TEST(Json, ErrorsCarryLineAndColumn) {
    auto j = Json::parse("{\n  \"a\": 1,\n  \"b\": ]\n}", "rec.json");
    ASSERT_FALSE(j);
    ASSERT_TRUE(j.error().location);
    EXPECT_EQ(j.error().location->file, "rec.json");
    EXPECT_EQ(j.error().location->line, 3);
    EXPECT_EQ(j.error().location->column, 8);
}

TEST(Json, RejectsMalformedInput) {
    for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "01x", "\"abc", "tru", "[1] 2", "\"\\q\"",
                            "\"\\ud800\"", "1e", "-", "{\"a\":1,}", "\"a\nb\""}) {
        auto j = Json::parse(bad);
        EXPECT_FALSE(j) << "accepted: " << bad;
    }
    std::string deep(10000, '[');
    EXPECT_FALSE(Json::parse(deep)); // depth limit, no stack overflow
}

TEST(Json, TypedAccessFallsBack) {
    Json j = Json::parse(R"({"n": 3, "s": "x"})").value();
    EXPECT_EQ(j["n"].asString("none"), "none");
    EXPECT_EQ(j["s"].asNumber(7), 7);
    EXPECT_TRUE(j["missing"].isNull());
    EXPECT_TRUE(j["n"]["deeper"].isNull());
}

} // namespace
} // namespace ts::tamp
