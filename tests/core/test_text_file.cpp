// SPDX-License-Identifier: Apache-2.0
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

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

/// A fresh folder under the temp dir, removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name)
        : path(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path, ec);
    }
    [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string contentsOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writePlain(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// --- reading: only regular files, every read capped -----------------------------------------

TEST(TextFile, FifoIsRefusedWithoutBlocking) {
    const TempDir dir("ts_fifo");
    const std::string fifo = dir.file("pipe.xml");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Opening a FIFO with no writer blocks forever; the reader must refuse it instead (the
    // test's ctest TIMEOUT catches a regression).
    auto r = readTextFile(fifo);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::BadInput);
    EXPECT_NE(r.error().message.find("is a FIFO (named pipe)"), std::string::npos)
        << r.error().message;
    EXPECT_NE(r.error().message.find(fifo), std::string::npos) << r.error().message;
}

TEST(TextFile, DevicesAreRefusedBeforeReading) {
    // /dev/zero reports size 0 and never ends: without the type check it eats memory.
    for (const char* dev : {"/dev/zero", "/dev/null", "/dev/urandom"}) {
        auto r = readTextFile(dev, 1u << 20);
        ASSERT_FALSE(r) << dev;
        EXPECT_EQ(r.error().code, ErrorCode::BadInput) << dev;
        EXPECT_NE(r.error().message.find("character device"), std::string::npos)
            << r.error().message;
    }
}

TEST(TextFile, DirectoryAndSymlinkLoopAreNamedForWhatTheyAre) {
    const TempDir dir("ts_kinds");
    auto d = readTextFile(dir.path.string());
    ASSERT_FALSE(d);
    EXPECT_NE(d.error().message.find("is a directory"), std::string::npos) << d.error().message;

    const std::string a = dir.file("a"), b = dir.file("b");
    ASSERT_EQ(::symlink(b.c_str(), a.c_str()), 0);
    ASSERT_EQ(::symlink(a.c_str(), b.c_str()), 0);
    auto loop = readTextFile(a);
    ASSERT_FALSE(loop);
    EXPECT_NE(loop.error().message.find("symlink loop"), std::string::npos) << loop.error().message;
    EXPECT_EQ(loop.error().message.find("no such file"), std::string::npos) << loop.error().message;

    auto missing = readRegularFile(dir.file("none"), 10);
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_EQ(missing.error().message, "no such file");
}

TEST(TextFile, ReadStopsAtTheLimitExactly) {
    const TempDir dir("ts_limit");
    const std::string path = dir.file("ten");
    writePlain(path, std::string(10, 'x'));
    auto exact = readTextFile(path, 10);
    ASSERT_TRUE(exact);
    EXPECT_EQ(exact->size(), 10u);
    EXPECT_FALSE(readTextFile(path, 9));
}

// --- the atomic writer ------------------------------------------------------------------------

TEST(TextFile, AtomicWriteThroughASymlinkReplacesTheTargetAndKeepsTheLink) {
    const TempDir dir("ts_link");
    const std::string target = dir.file("real.txt"), link = dir.file("link.txt");
    writePlain(target, "old");
    ASSERT_EQ(::symlink("real.txt", link.c_str()), 0); // relative, as people make them
    ASSERT_TRUE(writeFileAtomic(link, "new"));
    struct stat st {};
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the symlink was replaced by a file";
    EXPECT_EQ(contentsOf(target), "new");
    // A dangling link creates the file it names.
    const std::string dangling = dir.file("dangling.txt");
    ASSERT_EQ(::symlink("created.txt", dangling.c_str()), 0);
    ASSERT_TRUE(writeFileAtomic(dangling, "made"));
    ASSERT_EQ(::lstat(dangling.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode));
    EXPECT_EQ(contentsOf(dir.file("created.txt")), "made");
}

TEST(TextFile, AtomicWriteKeepsModeAndOwner) {
    const TempDir dir("ts_mode");
    const std::string path = dir.file("private.xml");
    writePlain(path, "secret");
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    struct stat before {};
    ASSERT_EQ(::stat(path.c_str(), &before), 0);
    ASSERT_TRUE(writeFileAtomic(path, "still secret"));
    struct stat after {};
    ASSERT_EQ(::stat(path.c_str(), &after), 0);
    EXPECT_EQ(after.st_mode & 07777, 0600u) << std::oct << (after.st_mode & 07777);
    EXPECT_EQ(after.st_uid, before.st_uid);
    EXPECT_EQ(after.st_gid, before.st_gid);
    EXPECT_EQ(contentsOf(path), "still secret");
    // A new file follows the umask like any other program's (0666 & ~umask).
    const mode_t mask = ::umask(022);
    ASSERT_TRUE(writeFileAtomic(dir.file("new.txt"), "x"));
    ::umask(mask);
    ASSERT_EQ(::stat(dir.file("new.txt").c_str(), &after), 0);
    EXPECT_EQ(after.st_mode & 07777, 0644u) << std::oct << (after.st_mode & 07777);
}

TEST(TextFile, AtomicWriteRefusesAReadOnlyFileUnlessAsked) {
    const TempDir dir("ts_readonly");
    const std::string path = dir.file("frozen.txt");
    writePlain(path, "keep me");
    ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
    auto r = writeFileAtomic(path, "overwritten");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("read-only"), std::string::npos) << r.error().message;
    EXPECT_EQ(contentsOf(path), "keep me");
    WriteOptions force;
    force.overwriteReadOnly = true;
    ASSERT_TRUE(writeFileAtomic(path, "overwritten", force));
    EXPECT_EQ(contentsOf(path), "overwritten");
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0444u);
}

TEST(TextFile, AtomicWriteToACharacterDeviceWritesThroughAndKeepsTheNode) {
    struct stat before {};
    ASSERT_EQ(::stat("/dev/null", &before), 0);
    ASSERT_TRUE(writeFileAtomic("/dev/null", "discarded"));
    struct stat after {};
    ASSERT_EQ(::stat("/dev/null", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_rdev, before.st_rdev);
    EXPECT_EQ(after.st_mode, before.st_mode);
    EXPECT_EQ(after.st_ino, before.st_ino);

    // The same through a symlink in a temp folder (what `--out` given a link to a device
    // does); with the privilege to make one, also a device node of our own.
    const TempDir dir("ts_device");
    const std::string link = dir.file("out");
    ASSERT_EQ(::symlink("/dev/null", link.c_str()), 0);
    ASSERT_TRUE(writeFileAtomic(link, "discarded"));
    ASSERT_EQ(::lstat(link.c_str(), &after), 0);
    EXPECT_TRUE(S_ISLNK(after.st_mode));
    const std::string node = dir.file("null");
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        ASSERT_TRUE(writeFileAtomic(node, "discarded"));
        ASSERT_EQ(::stat(node.c_str(), &after), 0);
        EXPECT_TRUE(S_ISCHR(after.st_mode)) << "the device node was replaced";
        EXPECT_EQ(after.st_rdev, makedev(1, 3));
    }
}

TEST(TextFile, AtomicWriteToAFifoWithoutReaderFailsInsteadOfHanging) {
    const TempDir dir("ts_wfifo");
    const std::string fifo = dir.file("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto r = writeFileAtomic(fifo, "x");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("no process reads"), std::string::npos) << r.error().message;
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    // With a reader, the bytes go through the pipe.
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    ASSERT_TRUE(writeFileAtomic(fifo, "through"));
    char buf[16] = {};
    EXPECT_EQ(::read(reader, buf, sizeof buf), 7);
    EXPECT_EQ(std::string(buf), "through");
    ::close(reader);
}

TEST(TextFile, AtomicWriteRefusesADirectory) {
    const TempDir dir("ts_wdir");
    auto r = writeFileAtomic(dir.path.string(), "x");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("directory"), std::string::npos) << r.error().message;
    EXPECT_TRUE(fs::is_directory(dir.path));
}

TEST(TextFile, Utf8Validation) {
    EXPECT_TRUE(isValidUtf8("plain ascii"));
    EXPECT_TRUE(isValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
    EXPECT_EQ(firstInvalidUtf8("ab\xff"), std::optional<std::size_t>(2));
    EXPECT_FALSE(isValidUtf8("\xc0\xaf"));         // overlong '/'
    EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));     // a UTF-16 surrogate
    EXPECT_FALSE(isValidUtf8("\xf4\x90\x80\x80")); // above U+10FFFF
    EXPECT_FALSE(isValidUtf8("\xe2\x82"));         // truncated
}

} // namespace
} // namespace ts::core
