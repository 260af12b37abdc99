#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace kage::core {

/** Accumulated figures of one named timer: calls, total and last time, worst time. */
struct TimerStats {
    std::uint64_t calls = 0;
    double totalMs = 0;
    double lastMs = 0;
    double maxMs = 0;
    double meanMs() const { return calls ? totalMs / double(calls) : 0.0; }
};

/**
 * Named counters and timers that a running game (or the studio's debug panels) can query.
 * \code
 * { kage::core::ScopedTimer timer("ai.think"); agents.think(); }
 * kage::core::Profiler::instance().count("cutting.pieces", pieces.size());
 * double ms = kage::core::Profiler::instance().timer("ai.think").lastMs;
 * \endcode
 */
class Profiler {
public:
    static Profiler& instance();

    void count(const std::string& name, std::int64_t amount = 1);
    std::int64_t counter(const std::string& name) const;
    void record(const std::string& name, double milliseconds);
    TimerStats timer(const std::string& name) const;

    std::map<std::string, std::int64_t> counters() const;
    std::map<std::string, TimerStats> timers() const;
    void reset();

private:
    mutable std::mutex m_mutex;
    std::map<std::string, std::int64_t> m_counters;
    std::map<std::string, TimerStats> m_timers;
};

/** Times its own lifetime into a Profiler timer. */
class ScopedTimer {
public:
    explicit ScopedTimer(std::string name, Profiler& profiler = Profiler::instance())
        : m_name(std::move(name)), m_profiler(profiler), m_start(std::chrono::steady_clock::now()) {
    }
    ~ScopedTimer() {
        auto elapsed = std::chrono::steady_clock::now() - m_start;
        m_profiler.record(m_name, std::chrono::duration<double, std::milli>(elapsed).count());
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    std::string m_name;
    Profiler& m_profiler;
    std::chrono::steady_clock::time_point m_start;
};

} // namespace kage::core
