// SPDX-License-Identifier: Apache-2.0
// core::parseJson / core::dumpJson: nlohmann-json with file:line:column errors and a writer
// that never throws and never writes invalid JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/json.h"

namespace ts::core {
namespace {

TEST(Json, RoundTripKeepsValuesAndOrder) {
    Json j;
    j["b"] = 1;
    j["a"] = Json::array({1.5, -2.25e-7, true, nullptr, "x\"y\\z\n\t\x01"});
    j["nested"] = Json{{"k", Json::array()}, {"o", Json::object()}};
    j["big"] = std::int64_t{9007199254740993}; // 2^53 + 1: not a double
    j["seed"] = std::numeric_limits<std::uint64_t>::max();
    for (int indent : {-1, 0, 2}) {
        auto back = parseJson(dumpJson(j, indent));
        ASSERT_TRUE(back) << back.error().format();
        EXPECT_EQ(*back, j) << dumpJson(j, indent);
        EXPECT_EQ(back->begin().key(), "b");
    }
    EXPECT_EQ(parseJson(dumpJson(j))->at("big").get<std::int64_t>(), 9007199254740993);
    EXPECT_EQ(parseJson(dumpJson(j))->at("seed").get<std::uint64_t>(),
              std::numeric_limits<std::uint64_t>::max());
}

TEST(Json, DoublesRoundTripExactly) {
    for (double d : {0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 123456.789}) {
        auto back = parseJson(dumpJson(Json(d)));
        ASSERT_TRUE(back);
        EXPECT_EQ(back->get<double>(), d);
    }
}

TEST(Json, NonFiniteNumbersAreWrittenAsNull) {
    const Json j = Json::array({std::nan(""), std::numeric_limits<double>::infinity()});
    EXPECT_EQ(dumpJson(j), "[null,null]");
}

TEST(Json, ParsesUnicodeEscapes) {
    auto j = parseJson(R"(["\u00e9", "\ud83d\ude00", "\u0041"])");
    ASSERT_TRUE(j) << j.error().format();
    EXPECT_EQ((*j)[0].get<std::string>(), "\xC3\xA9");
    EXPECT_EQ((*j)[1].get<std::string>(), "\xF0\x9F\x98\x80");
    EXPECT_EQ((*j)[2].get<std::string>(), "A");
}

TEST(Json, ErrorsCarryFileLineAndColumn) {
    auto j = parseJson("{\n  \"a\": 1,\n  \"b\": ]\n}", "rec.json");
    ASSERT_FALSE(j);
    ASSERT_TRUE(j.error().location);
    EXPECT_EQ(j.error().location->file, "rec.json");
    EXPECT_EQ(j.error().location->line, 3);
    EXPECT_EQ(j.error().location->column, 8);
    EXPECT_NE(j.error().format().find("rec.json:3:8"), std::string::npos) << j.error().format();
    EXPECT_EQ(j.error().format().find("json.exception"), std::string::npos) << j.error().format();
}

TEST(Json, RejectsMalformedInput) {
    for (const char* bad :
         {"", "{", "[1,]", "{\"a\" 1}", "01x", "\"abc", "tru", "[1] 2", "\"\\q\"", "\"\\ud800\"",
          "1e", "-", "{\"a\":1,}", "\"a\nb\"", "NaN", "[1 /*c*/]"}) {
        auto j = parseJson(bad);
        EXPECT_FALSE(j) << "accepted: " << bad;
    }
    EXPECT_FALSE(parseJson(std::string(10000, '['))); // unterminated, and no stack overflow
    std::string deep = std::string(10000, '[') + std::string(10000, ']');
    EXPECT_TRUE(parseJson(deep)); // nesting is not limited by the stack
}

TEST(Json, InvalidUtf8InInputIsAnErrorAtItsPlace) {
    auto j = parseJson("{\n \"name\": \"w\xFFrfel\"\n}", "bad.json");
    ASSERT_FALSE(j);
    ASSERT_TRUE(j.error().location);
    EXPECT_EQ(j.error().location->line, 2);
}

TEST(Json, InvalidUtf8IsWrittenAsReplacementCharacters) {
    // nlohmann's own dump() throws type_error 316 here; dumpJson() must not.
    const Json j = {{"world", std::string("w\xFFrfel\xC3")}, {"ok", "w\xC3\xBCrfel"}};
    std::string text;
    ASSERT_NO_THROW(text = dumpJson(j, 1));
    auto back = parseJson(text);
    ASSERT_TRUE(back) << text;
    EXPECT_EQ((*back)["world"].get<std::string>(), "w\xEF\xBF\xBDrfel\xEF\xBF\xBD");
    EXPECT_EQ((*back)["ok"].get<std::string>(), "w\xC3\xBCrfel");
}

} // namespace
} // namespace ts::core
