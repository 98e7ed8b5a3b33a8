// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "pddl/grounder.h"
#include "pddl/parser.h"

namespace ts::pddl::testing {

inline std::string dataPath(const std::string& name) {
    return std::string(TS_SOURCE_DIR) + "/tests/pddl/data/" + name;
}

inline std::string benchmarksDir() {
    return std::string(TS_SHARED_DIR) + "/benchmarks";
}

inline std::string readData(const std::string& name) {
    auto text = core::readTextFile(dataPath(name));
    EXPECT_TRUE(text.has_value()) << name;
    return text ? *text : std::string();
}

struct Loaded {
    Domain domain;
    Problem problem;
};

inline Loaded load(const std::string& domainFile, const std::string& problemFile) {
    Loaded l;
    auto d = parseDomainFile(dataPath(domainFile));
    EXPECT_TRUE(d.has_value()) << (d ? "" : d.error().format());
    if (!d) return l;
    l.domain = *d;
    auto p = parseProblemFile(dataPath(problemFile), l.domain);
    EXPECT_TRUE(p.has_value()) << (p ? "" : p.error().format());
    if (p) l.problem = *p;
    return l;
}

} // namespace ts::pddl::testing
