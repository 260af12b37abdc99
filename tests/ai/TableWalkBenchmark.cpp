// The table walk alone: 1,024 agents running the shipped guard table on random sense values.
// Goal: at least 20 million pair evaluations per second on one core (printed as pairs/s).
#include "runtime/ai/StateMachine.h"
#include "runtime/ai/TableSet.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace kage::ai;

namespace {

std::string root() {
    if (const char* r = std::getenv("KAGE_ROOT"); r && *r) return r;
    return KAGE_SOURCE_DIR;
}

void BM_GuardTableWalk(benchmark::State& state) {
    kage::core::Diagnostics diagnostics;
    TableCatalog catalog;
    auto tables = TableSet::compile(root() + "/packages/Base/behaviours/Guard.ssmap", catalog,
                                    Library::builtin(), diagnostics);
    if (!tables) {
        state.SkipWithError(diagnostics.toString().c_str());
        return;
    }
    constexpr int kAgents = 1024;
    constexpr int kFrames = 64; // distinct random sense frames, cycled
    const int slots = tables->senseSlotCount();
    std::mt19937 random(12345);
    std::bernoulli_distribution coin(0.3);
    // values[frame][agent][slot], slot 0 (Default) always 1.
    std::vector<std::uint8_t> values(std::size_t(kFrames) * kAgents * std::size_t(slots));
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = (i % std::size_t(slots)) == 0 ? 1 : coin(random);
    const int global = Library::builtin().stateIndex("StateGlobal");
    std::vector<StateMachine> agents;
    agents.reserve(kAgents);
    for (int i = 0; i < kAgents; ++i) {
        agents.emplace_back(*tables, 0, tables->table(0).defaults[std::size_t(i % 2)], global);
        agents.back().start();
    }
    std::int64_t evaluated = 0;
    int frame = 0;
    for (auto _ : state) {
        const std::uint8_t* base =
            values.data() + std::size_t(frame) * kAgents * std::size_t(slots);
        for (int i = 0; i < kAgents; ++i) {
            const std::uint8_t* v = base + std::size_t(i) * std::size_t(slots);
            evaluated += agents[std::size_t(i)].think([v](int slot) { return v[slot] != 0; });
        }
        frame = (frame + 1) % kFrames;
        benchmark::ClobberMemory();
    }
    state.counters["pairs/s"] = benchmark::Counter(double(evaluated), benchmark::Counter::kIsRate);
    state.counters["agents"] = kAgents;
    state.SetItemsProcessed(state.iterations() * kAgents);
}

} // namespace

BENCHMARK(BM_GuardTableWalk)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
    // --kage-smoke (the CTest smoke run) is ours, not Google Benchmark's.
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i)
        if (std::string(argv[i]) != "--kage-smoke") args.push_back(argv[i]);
    int count = int(args.size());
    benchmark::Initialize(&count, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
