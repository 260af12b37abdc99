// io::writeFileAtomically on a team's tree: symbolic links are followed and kept, temporary files
// name their writer, and removeStaleTemporaryFiles removes only those whose writer is gone.
#include "runtime/io/File.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace kage;
namespace fs = std::filesystem;

namespace {

class AtomicWriteTest : public testing::Test {
protected:
    void SetUp() override {
        const auto* info = testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(testing::TempDir()) /
                ("kage-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    fs::path file(const std::string& name, const std::string& content) const {
        fs::path path = m_dir / name;
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << content;
        return path;
    }

    fs::path m_dir;
};

std::string read(const fs::path& path) {
    return io::readTextFile(path.string(), 1u << 20).value_or("<unreadable>");
}

/** The id of a process that has certainly ended (a child that exited and was reaped). */
pid_t deadProcessId() {
    pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

std::string temporaryName(const std::string& file, pid_t pid, const std::string& tag) {
    return "." + file + ".kage-tmp-" + std::to_string(pid) + "-" + tag;
}

} // namespace

TEST_F(AtomicWriteTest, ASymbolicLinkStaysALinkAndItsTargetIsReplacedInItsOwnFolder) {
    fs::path target = file("real/scene.kscene", "old");
    fs::create_directories(m_dir / "links");
    fs::path link = m_dir / "links" / "scene.kscene";
    fs::create_symlink("../real/scene.kscene", link); // relative, as git stores links
    std::string error;
    ASSERT_TRUE(io::writeFileAtomically(link.string(), "new", &error)) << error;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(fs::read_symlink(link), fs::path("../real/scene.kscene"));
    EXPECT_EQ(read(target), "new");
    // Nothing is left beside the link or the target.
    EXPECT_EQ(std::distance(fs::directory_iterator(m_dir / "links"), fs::directory_iterator()), 1);
    EXPECT_EQ(std::distance(fs::directory_iterator(m_dir / "real"), fs::directory_iterator()), 1);

    // A chain of links ends at the same file; a loop is refused and writes nothing.
    fs::create_symlink(link, m_dir / "second.kscene");
    ASSERT_TRUE(io::writeFileAtomically((m_dir / "second.kscene").string(), "third", &error));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(m_dir / "second.kscene")));
    EXPECT_EQ(read(target), "third");
    fs::create_symlink("loop-b", m_dir / "loop-a");
    fs::create_symlink("loop-a", m_dir / "loop-b");
    EXPECT_FALSE(io::writeFileAtomically((m_dir / "loop-a").string(), "x", &error));
    EXPECT_NE(error.find("symbolic links"), std::string::npos) << error;
}

TEST_F(AtomicWriteTest, AWriterKilledMidWayLeavesTheOriginalAndANamedTemporaryFile) {
    fs::path target = file("scene.kscene", "original");
    // The child is killed inside its write, as by `kill -9`: the file size limit sends it
    // SIGXFSZ, whose default action ends it on the spot.
    pid_t writer = ::fork();
    if (writer == 0) {
        struct rlimit limit {
            4096, 4096
        };
        ::setrlimit(RLIMIT_FSIZE, &limit);
        io::writeFileAtomically(target.string(), std::string(1u << 20, 'n'));
        ::_exit(0); // not reached
    }
    int status = 0;
    ::waitpid(writer, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(read(target), "original");
    std::vector<fs::path> temporaries;
    for (const auto& entry : fs::directory_iterator(m_dir))
        if (entry.path() != target) temporaries.push_back(entry.path());
    ASSERT_EQ(temporaries.size(), 1u);
    const std::string prefix = ".scene.kscene.kage-tmp-" + std::to_string(writer) + "-";
    EXPECT_EQ(temporaries[0].filename().string().rfind(prefix, 0), 0u) << temporaries[0];

    // The next run in the folder removes it, and only it.
    std::vector<std::string> removed;
    EXPECT_EQ(io::removeStaleTemporaryFiles(m_dir.string(), &removed), 1u);
    EXPECT_EQ(removed, std::vector<std::string>{temporaries[0].string()});
    EXPECT_EQ(read(target), "original");
    EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 1);
}

TEST_F(AtomicWriteTest, OnlyTemporaryFilesOfEndedWritersAreRemoved) {
    const pid_t dead = deadProcessId();
    ASSERT_EQ(::kill(dead, 0), -1);
    fs::path stale = file(temporaryName("scene.kscene", dead, "Xy9Zq1"), std::string(4096, 's'));
    fs::path ours = file(temporaryName("scene.kscene", ::getpid(), "Ab12Cd"), "ours");

    // A child that is still writing (sleeping, to the test) keeps its file.
    pid_t sleeper = ::fork();
    if (sleeper == 0) {
        ::pause();
        ::_exit(0);
    }
    fs::path writing = file(temporaryName("level.kscene", sleeper, "Qw3Er4"), "writing");

    // Names that record no writer, or only look similar, are never touched.
    fs::path older = file(".scene.kscene.kage-tmp-AbCdEf", "no id: writer unknown");
    fs::path plain = file("scene.kscene", "<scene/>");
    fs::path lookalike = file(temporaryName("x", dead, "toolong1"), "not ours");
    fs::create_directories(m_dir / temporaryName("folder", dead, "Fo1der"));
    fs::create_symlink(plain, m_dir / temporaryName("link", dead, "L1nk00"));

    std::vector<std::string> removed;
    EXPECT_EQ(io::removeStaleTemporaryFiles(m_dir.string(), &removed), 1u);
    EXPECT_EQ(removed, std::vector<std::string>{stale.string()});
    EXPECT_FALSE(fs::exists(stale));
    for (const fs::path& kept : {ours, writing, older, plain, lookalike})
        EXPECT_TRUE(fs::exists(kept)) << kept;
    EXPECT_TRUE(fs::is_directory(m_dir / temporaryName("folder", dead, "Fo1der")));
    EXPECT_TRUE(fs::is_symlink(m_dir / temporaryName("link", dead, "L1nk00")));

    // Once the sleeping writer is gone, its file is stale too.
    ::kill(sleeper, SIGKILL);
    int status = 0;
    ::waitpid(sleeper, &status, 0);
    EXPECT_EQ(io::removeStaleTemporaryFiles(m_dir.string()), 1u);
    EXPECT_FALSE(fs::exists(writing));
    EXPECT_TRUE(fs::exists(ours));
}

TEST_F(AtomicWriteTest, ALockedTemporaryFileIsKeptWhateverItsName) {
    // A writer whose id this process cannot see (another pid namespace, another host on a shared
    // folder) still holds the flock: the file stays.
    const pid_t dead = deadProcessId();
    fs::path locked = file(temporaryName("scene.kscene", dead, "L0cked"), "elsewhere");
    pid_t holder = ::fork();
    if (holder == 0) {
        int fd = ::open(locked.c_str(), O_RDONLY);
        ::flock(fd, LOCK_EX);
        ::pause();
        ::_exit(0);
    }
    // Wait until the child holds the lock.
    for (int i = 0; i < 500; ++i) {
        int fd = ::open(locked.c_str(), O_RDONLY);
        bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
        ::close(fd);
        if (!free) break;
        ::usleep(10000);
    }
    EXPECT_EQ(io::removeStaleTemporaryFiles(m_dir.string()), 0u);
    EXPECT_TRUE(fs::exists(locked));
    ::kill(holder, SIGKILL);
    int status = 0;
    ::waitpid(holder, &status, 0);
    EXPECT_EQ(io::removeStaleTemporaryFiles(m_dir.string()), 1u);
    EXPECT_FALSE(fs::exists(locked));
}
