// SPDX-License-Identifier: Apache-2.0
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/text_file.h"

namespace ts::core {
namespace {

namespace fs = std::filesystem;

TEST(TextFile, AtomicWriteReplacesAndReads) {
    const fs::path dir = fs::temp_directory_path() / "ts_test_text_file";
    fs::create_directories(dir);
    const std::string path = (dir / "a.txt").string();
    ASSERT_TRUE(writeFileAtomic(path, "first"));
    ASSERT_TRUE(writeFileAtomic(path, "second"));
    auto text = readTextFile(path);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, "second");
    // No temporary files left behind.
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir))
        count += e.is_regular_file();
    EXPECT_EQ(count, 1);
    fs::remove_all(dir);
}

TEST(TextFile, MissingFileIsNotFound) {
    auto r = readTextFile("/nonexistent/definitely/missing.txt");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::NotFound);
}

TEST(TextFile, SizeLimitIsEnforced) {
    const std::string path = (fs::temp_directory_path() / "ts_big.txt").string();
    { std::ofstream(path) << std::string(100, 'x'); }
    auto r = readTextFile(path, 10);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::BadInput);
    fs::remove(path);
}

TEST(TextFile, WriteIntoMissingFolderFails) {
    auto r = writeFileAtomic("/nonexistent/folder/x.txt", "x");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Io);
}

} // namespace
} // namespace ts::core
