// SPDX-License-Identifier: Apache-2.0
// The XML syntax scan that puts malformed world files into words (issue 15, item 13).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/xml_syntax.h"

namespace {

using ts::core::findXmlSyntaxIssue;

struct Expect {
    const char* xml;
    int line, column;
    const char* words;
};

TEST(XmlSyntax, NamesTheProblemWithLineAndColumn) {
    const Expect cases[] = {
        {"<world>\n  <robot x=0/>\n</world>", 2, 12, "must be in quotes"},
        {"<world>\n  <robot x=\"0\"y=\"1\"/>\n</world>", 2, 15, "separated by a space"},
        {"<world>\n  <robot x=\"0\" x=\"1\"/>\n</world>", 2, 16, "appears twice"},
        {"<world>\n  <robot x=\"0/>\n</world>", 2, 12, "contains '<'"},
        {"<world>\n  <robot x/>\n</world>", 2, 11, "has no value"},
        {"<world>\n  <table>\n</world>", 3, 1, "does not match <table> opened at line 2, column 3"},
        {"<world>\n  <!-- note\n</world>", 2, 3, "comment"},
        {"<world>\n  < robot/>\n</world>", 2, 4, "'<' must start a tag"},
        {"<world>\n</robot>", 2, 1, "does not match"},
        {"</world>", 1, 1, "never opened"},
        {"<world>\n  <robot/>\n", 1, 1, "never closed"},
        {"", 1, 1, "no XML element"},
        // Columns count characters, not UTF-8 bytes.
        {"<world>\n  <würfel x=1/>\n</world>", 2, 13, "must be in quotes"},
    };
    for (const Expect& c : cases) {
        const auto issue = findXmlSyntaxIssue(c.xml);
        ASSERT_TRUE(issue.has_value()) << c.xml;
        EXPECT_EQ(issue->line, c.line) << c.xml << ": " << issue->message;
        EXPECT_EQ(issue->column, c.column) << c.xml << ": " << issue->message;
        EXPECT_NE(issue->message.find(c.words), std::string::npos) << issue->message;
    }
}

TEST(XmlSyntax, WellFormedFilesPass) {
    EXPECT_FALSE(findXmlSyntaxIssue("<?xml version=\"1.0\"?>\n<!-- c -->\n<!DOCTYPE w [<!ENTITY "
                                    "a \"b\">]>\n<w a='1' b=\"x > y\"><![CDATA[<not a tag>]]><e/>"
                                    "</w>\n"));
    // Every bundled world.
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(TS_SOURCE_DIR "/worlds")) {
        if (entry.path().extension() != ".xml") continue;
        std::ifstream in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        const auto issue = findXmlSyntaxIssue(text.str());
        EXPECT_FALSE(issue.has_value()) << entry.path() << ": " << (issue ? issue->message : "");
        ++n;
    }
    EXPECT_GT(n, 3);
}

} // namespace
