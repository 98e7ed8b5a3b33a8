// SPDX-License-Identifier: Apache-2.0
// Replays every input the PDDL fuzzer ever crashed on (tests/fuzz/regressions/fuzz_pddl/).
#include <filesystem>

#include <gtest/gtest.h>

#include "../fuzz/fuzz_pddl_body.h"
#include "core/text_file.h"

namespace ts::pddl {
namespace {

TEST(PddlFuzzRegressions, EveryKeptInputIsHandled) {
    const std::filesystem::path dir(TS_PDDL_FUZZ_REGRESSIONS);
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no regression folder";
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        auto data = core::readTextFile(entry.path().string());
        ASSERT_TRUE(data.has_value());
        SCOPED_TRACE(entry.path().string());
        fuzzPddlOne(reinterpret_cast<const std::uint8_t*>(data->data()), data->size());
        ++count;
    }
    EXPECT_GT(count, 0u);
}

} // namespace
} // namespace ts::pddl
