#pragma once

// What the benchmarks measure with: the CTest smoke switch, one thread's CPU clock (what one
// core spends, whatever else the shared machine runs) and the median the figures report.

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace kage::bench {

/** KAGE_BENCH_SMOKE set: the CTest smoke run (a small world, few iterations). */
inline bool smoke() {
    return std::getenv("KAGE_BENCH_SMOKE") != nullptr;
}

/** CPU time of this thread, seconds. */
inline double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

/** The middle sample (the upper one of an even count); 0 for none. */
inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace kage::bench
