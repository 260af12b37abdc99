#include "runtime/core/Log.h"
#include "runtime/core/Profile.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace kage::core;

TEST(Log, LevelsFilterAndSinksReceive) {
    std::vector<LogRecord> seen;
    auto sink = std::make_shared<CallbackSink>([&](const LogRecord& r) { seen.push_back(r); });
    Logger& logger = Logger::instance();
    logger.addSink(sink);
    logger.setLevel(LogLevel::Info);
    log(LogLevel::Debug, "test", "hidden");
    log(LogLevel::Warning, "test", "shown");
    logger.removeSink(sink);
    log(LogLevel::Error, "test", "after removal");
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].message, "shown");
    EXPECT_EQ(seen[0].channel, "test");
}

TEST(Log, FileSinkAppendsLines) {
    std::string path = testing::TempDir() + "kage-log-test.txt";
    std::remove(path.c_str());
    {
        auto sink = std::make_shared<FileSink>(path);
        ASSERT_TRUE(sink->isOpen());
        Logger::instance().addSink(sink);
        log(LogLevel::Error, "io", "disk on fire");
        Logger::instance().removeSink(sink);
    }
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "error [io] disk on fire");
}

TEST(Profile, CountersAndTimersAreQueryable) {
    Profiler profiler;
    profiler.count("pieces", 3);
    profiler.count("pieces");
    EXPECT_EQ(profiler.counter("pieces"), 4);
    { ScopedTimer t("work", profiler); }
    { ScopedTimer t("work", profiler); }
    TimerStats stats = profiler.timer("work");
    EXPECT_EQ(stats.calls, 2u);
    EXPECT_GE(stats.maxMs, stats.lastMs);
    EXPECT_EQ(profiler.timers().size(), 1u);
    profiler.reset();
    EXPECT_EQ(profiler.counter("pieces"), 0);
}
