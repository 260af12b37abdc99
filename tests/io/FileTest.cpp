// io::readTextFile and io::writeFileAtomically: the size cap, located errors, atomic replacement.
#include "runtime/io/File.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace kage;
namespace fs = std::filesystem;

namespace {

/** A fresh, empty folder for one test, removed afterwards. */
class FileTest : public testing::Test {
protected:
    void SetUp() override {
        const auto* info = testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(testing::TempDir()) /
                ("kage-file-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::string file(const std::string& name, const std::string& content) const {
        std::string path = (m_dir / name).string();
        std::ofstream(path, std::ios::binary) << content;
        return path;
    }

    fs::path m_dir;
};

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    return names;
}

} // namespace

TEST_F(FileTest, FilesOverTheCapAreRefusedWithALocatedMessage) {
    std::string path = file("big.txt", std::string(101, 'x'));
    core::Diagnostics diagnostics;
    EXPECT_FALSE(io::readTextFile(path, 100, diagnostics));
    ASSERT_EQ(diagnostics.errorCount(), 1);
    const core::Diagnostic& error = diagnostics.items().front();
    EXPECT_EQ(error.location.file, path);
    EXPECT_EQ(error.message, "the file is too large (the limit is 100 bytes)");
    EXPECT_EQ(diagnostics.toString().rfind(path + ": error: the file is too large", 0), 0u)
        << diagnostics.toString();

    // A caller may point the error somewhere else (the XML readers say line 1, column 1).
    core::Diagnostics located;
    EXPECT_FALSE(io::readTextFile(path, 100, located, {path, 1, 1}));
    ASSERT_EQ(located.errorCount(), 1);
    EXPECT_EQ(located.items().front().location.line, 1);

    // Exactly at the cap is allowed; the caps shipped today read as MiB.
    EXPECT_EQ(io::readTextFile(path, 101).value(), std::string(101, 'x'));
    std::string reason;
    EXPECT_FALSE(io::readTextFile(path, 100, &reason));
    EXPECT_NE(reason.find("too large"), std::string::npos);
    std::string huge = file("huge.bin", std::string(2u * 1024u * 1024u + 1, 'x'));
    EXPECT_FALSE(io::readTextFile(huge, 2u * 1024u * 1024u, &reason));
    EXPECT_EQ(reason, "the file is too large (the limit is 2 MiB)");
}

TEST_F(FileTest, FilesThatReportNoSizeAreCappedWhileReading) {
    // /proc files say they are empty; the cap must still hold once the bytes arrive.
    std::string reason;
    EXPECT_FALSE(io::readTextFile("/proc/self/status", 16, &reason));
    EXPECT_NE(reason.find("too large"), std::string::npos) << reason;
    EXPECT_TRUE(io::readTextFile("/proc/self/status", 1u << 20));
}

TEST_F(FileTest, ReadingAMissingFileOrAFolderIsAnError) {
    std::string missing = (m_dir / "missing.txt").string();
    std::string reason;
    EXPECT_FALSE(io::readTextFile(missing, 100, &reason));
    EXPECT_NE(reason.find("cannot open"), std::string::npos) << reason;

    core::Diagnostics diagnostics;
    EXPECT_FALSE(io::readTextFile(missing, 100, diagnostics));
    ASSERT_EQ(diagnostics.errorCount(), 1);
    EXPECT_EQ(diagnostics.items().front().location.file, missing);
    EXPECT_NE(diagnostics.toString().find(missing + ": error: cannot open"), std::string::npos)
        << diagnostics.toString();

    EXPECT_FALSE(io::readTextFile(m_dir.string(), 100, &reason));
    EXPECT_EQ(reason, "is a directory");
}

TEST_F(FileTest, BinaryContentIsReadUnchanged) {
    std::string bytes("a\0b\r\n\xff", 6);
    EXPECT_EQ(io::readTextFile(file("bytes.bin", bytes), 100).value(), bytes);
}

TEST_F(FileTest, AtomicWriteReplacesTheContentAndLeavesNoTemporaryFile) {
    std::string path = (m_dir / "scene.kscene").string();
    std::string error;
    ASSERT_TRUE(io::writeFileAtomically(path, "one", &error)) << error;
    EXPECT_EQ(io::readTextFile(path, 100).value(), "one");
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
    ASSERT_TRUE(io::writeFileAtomically(path, "two", &error)) << error;
    EXPECT_EQ(io::readTextFile(path, 100).value(), "two");
    EXPECT_EQ(entries(m_dir), std::vector<std::string>{"scene.kscene"});
    // The replacement keeps the permissions of the file it replaced.
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(FileTest, AFailedAtomicWriteReportsWhyAndLeavesNothing) {
    std::string error;
    EXPECT_FALSE(
        io::writeFileAtomically((m_dir / "no-such-folder" / "x.txt").string(), "x", &error));
    EXPECT_NE(error.find("temporary file"), std::string::npos) << error;
    EXPECT_TRUE(entries(m_dir).empty());

    // A folder in the way of the rename: the old entry stays, the temporary file is removed.
    fs::create_directories(m_dir / "taken" / "child");
    EXPECT_FALSE(io::writeFileAtomically((m_dir / "taken").string(), "x", &error));
    EXPECT_NE(error.find("rename failed"), std::string::npos) << error;
    EXPECT_EQ(entries(m_dir), std::vector<std::string>{"taken"});
    EXPECT_TRUE(fs::is_directory(m_dir / "taken"));
}
