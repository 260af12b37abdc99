#include "runtime/core/Profile.h"

#include <algorithm>

namespace kage::core {

Profiler& Profiler::instance() {
    static Profiler profiler;
    return profiler;
}

void Profiler::count(const std::string& name, std::int64_t amount) {
    std::lock_guard lock(m_mutex);
    m_counters[name] += amount;
}

std::int64_t Profiler::counter(const std::string& name) const {
    std::lock_guard lock(m_mutex);
    auto it = m_counters.find(name);
    return it == m_counters.end() ? 0 : it->second;
}

void Profiler::record(const std::string& name, double milliseconds) {
    std::lock_guard lock(m_mutex);
    TimerStats& stats = m_timers[name];
    ++stats.calls;
    stats.totalMs += milliseconds;
    stats.lastMs = milliseconds;
    stats.maxMs = std::max(stats.maxMs, milliseconds);
}

TimerStats Profiler::timer(const std::string& name) const {
    std::lock_guard lock(m_mutex);
    auto it = m_timers.find(name);
    return it == m_timers.end() ? TimerStats{} : it->second;
}

std::map<std::string, std::int64_t> Profiler::counters() const {
    std::lock_guard lock(m_mutex);
    return m_counters;
}

std::map<std::string, TimerStats> Profiler::timers() const {
    std::lock_guard lock(m_mutex);
    return m_timers;
}

void Profiler::reset() {
    std::lock_guard lock(m_mutex);
    m_counters.clear();
    m_timers.clear();
}

} // namespace kage::core
