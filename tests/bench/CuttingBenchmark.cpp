// Plane cut against CGAL 5.5's clip and against the floor (classifying every point).
//
//   bin/bench/kage_cutting_benchmark                     full run: 10k, 100k, 400k, 1M triangles
//   KAGE_BENCH_SMOKE=1 bin/bench/kage_cutting_benchmark  (the CTest smoke run) 10k only
//
// Each case cuts both sides with caps, UVs, tangents and piece separation, from the mesh in
// memory (its Topology built beforehand, as a cuttable object keeps it) to render-ready pieces.
// The summary prints median, p95, ns per triangle and the ratios to CGAL and to the floor.

#include "tests/bench/Measure.h"
#include "tests/cutting/CutCorpus.h"

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/cutting/ReferenceClip.h"
#include "runtime/geometry/Primitives.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace kage;
using namespace kage::cutting;

namespace {

struct BenchMesh {
    std::string name;
    geometry::Mesh mesh;
    std::shared_ptr<const geometry::Topology> topology;
    CutPlane plane;
};

std::map<std::string, std::vector<double>>& samples() {
    static std::map<std::string, std::vector<double>> s;
    return s;
}

std::vector<BenchMesh>& meshes() {
    static std::vector<BenchMesh> list = [] {
        std::vector<BenchMesh> out;
        auto add = [&](std::string name, geometry::Mesh m) {
            BenchMesh b{std::move(name), std::move(m), nullptr, {}};
            b.topology = b.mesh.sharedTopology();
            geometry::Aabb box = geometry::computeBounds(b.mesh);
            // Slightly off-centre and tilted, as a sword stroke would be.
            b.plane = {glm::dvec3(box.center()) + 0.031 * glm::dvec3(box.size()),
                       glm::dvec3(0.21, 1.0, 0.13)};
            out.push_back(std::move(b));
        };
        struct Size {
            const char* label;
            int torusMajor, torusMinor, tubeSegments, tubeHeight;
        };
        std::vector<Size> sizes = {{"10k", 100, 50, 100, 24}, {"100k", 400, 125, 500, 49}};
        if (!bench::smoke()) {
            sizes.push_back({"400k", 800, 250, 1000, 99});
            sizes.push_back({"1M", 1000, 500, 2000, 124});
        }
        for (const Size& s : sizes) {
            add(std::string("torus/") + s.label,
                geometry::makeTorus(1.0f, 0.3f, s.torusMajor, s.torusMinor));
            add(std::string("tube/") + s.label,
                geometry::makeTube(0.5f, 0.35f, 2.0f, s.tubeSegments, s.tubeHeight));
        }
        add("character/10k", corpus::characterLike(100, 51));
        add("character/60k", corpus::characterLike(250, 121));
        if (!bench::smoke()) {
            add("character/100k", corpus::characterLike(400, 126));
            add("character/400k", corpus::characterLike(800, 251));
            add("character/1M", corpus::characterLike(1250, 401));
        }
        if (bench::smoke()) {
            std::erase_if(out, [](const BenchMesh& b) { return b.mesh.triangleCount() > 12000; });
        }
        return out;
    }();
    return list;
}

void recordIteration(benchmark::State& state, const std::string& key, double seconds,
                     double cpuSeconds = -1) {
    state.SetIterationTime(seconds);
    samples()[key].push_back(seconds * 1e3);
    if (cpuSeconds >= 0) samples()[key + " cpu"].push_back(cpuSeconds * 1e3);
}

void cutBenchmark(benchmark::State& state, const BenchMesh* b) {
    PlaneCutter cutter;
    std::size_t pieces = 0;
    for (auto _ : state) {
        double cpu = bench::threadSeconds();
        auto start = std::chrono::steady_clock::now();
        CutResult r = cutter.cut(b->mesh, *b->topology, b->plane);
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        cpu = bench::threadSeconds() - cpu;
        benchmark::DoNotOptimize(r.pieces.data());
        pieces = r.pieces.size();
        recordIteration(state, "cut " + b->name, s, cpu);
    }
    state.counters["pieces"] = double(pieces);
    state.counters["triangles"] = double(b->mesh.triangleCount());
}

void classifyBenchmark(benchmark::State& state, const BenchMesh* b) {
    // The floor of any plane cut: the signed side of every welded point.
    std::vector<std::int8_t> side(b->topology->pointCount());
    const glm::dvec3 n = glm::normalize(b->plane.normal);
    const double offset = glm::dot(n, b->plane.point);
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        for (std::size_t p = 0; p < side.size(); ++p) {
            const glm::vec3& q = b->topology->pointPosition(static_cast<std::uint32_t>(p));
            double d = n.x * q.x + n.y * q.y + n.z * q.z - offset;
            side[p] = std::int8_t((d > 0) - (d < 0));
        }
        benchmark::DoNotOptimize(side.data());
        benchmark::ClobberMemory();
        recordIteration(
            state, "classify " + b->name,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
}

void cgalBenchmark(benchmark::State& state, const BenchMesh* b) {
    static std::map<std::string, std::unique_ptr<reference::ReferenceClipper>> clippers;
    auto& clipper = clippers[b->name];
    if (!clipper) clipper = std::make_unique<reference::ReferenceClipper>(b->mesh);
    for (auto _ : state) {
        double cpu = bench::threadSeconds();
        double ms = clipper->timedClipBothSides(b->plane);
        // CPU time includes the two mesh copies made before the clock of `ms` starts.
        recordIteration(state, "cgal " + b->name, ms / 1e3, bench::threadSeconds() - cpu);
    }
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    double pos = q * double(v.size() - 1);
    std::size_t i = static_cast<std::size_t>(pos);
    double f = pos - double(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

} // namespace

int main(int argc, char** argv) {
    for (const BenchMesh& b : meshes()) {
        const std::size_t tris = b.mesh.triangleCount();
        int cutIterations = tris >= 400000 ? 40 : 200;
        benchmark::RegisterBenchmark(("cut/" + b.name).c_str(), cutBenchmark, &b)
            ->UseManualTime()
            ->Iterations(cutIterations)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("classify/" + b.name).c_str(), classifyBenchmark, &b)
            ->UseManualTime()
            ->Iterations(200)
            ->Unit(benchmark::kMillisecond);
        int cgalIterations = bench::smoke() ? 1 : (tris >= 400000 ? 2 : 6);
        benchmark::RegisterBenchmark(("cgal_clip_both_sides/" + b.name).c_str(), cgalBenchmark, &b)
            ->UseManualTime()
            ->Iterations(cgalIterations)
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();

    std::printf("\nwall clock (shared machine: compare ratios within one run), then CPU time of "
                "the cutting thread\n");
    std::printf("%-16s %8s %9s %9s %8s %10s %10s %9s %9s | %9s %9s %8s %9s\n", "mesh", "tris",
                "cut med", "cut p95", "ns/tri", "cgal med", "floor med", "cgal/cut", "cut/floor",
                "cpu med", "cpu p95", "ns/tri", "cgal/cut");
    for (const BenchMesh& b : meshes()) {
        auto& cut = samples()["cut " + b.name];
        auto& cgal = samples()["cgal " + b.name];
        auto& floor = samples()["classify " + b.name];
        if (cut.empty()) continue;
        auto& cutCpu = samples()["cut " + b.name + " cpu"];
        auto& cgalCpu = samples()["cgal " + b.name + " cpu"];
        double med = quantile(cut, 0.5), p95 = quantile(cut, 0.95), cgalMed = quantile(cgal, 0.5),
               floorMed = quantile(floor, 0.5);
        double cpuMed = quantile(cutCpu, 0.5), cpuP95 = quantile(cutCpu, 0.95),
               cgalCpuMed = quantile(cgalCpu, 0.5);
        const double tris = double(b.mesh.triangleCount());
        std::printf("%-16s %8zu %7.3fms %7.3fms %8.1f %8.1fms %8.4fms %8.1fx %8.1fx | %7.3fms "
                    "%7.3fms %8.1f %8.1fx\n",
                    b.name.c_str(), b.mesh.triangleCount(), med, p95, med * 1e6 / tris, cgalMed,
                    floorMed, cgal.empty() ? 0.0 : cgalMed / med,
                    floorMed > 0 ? med / floorMed : 0.0, cpuMed, cpuP95, cpuMed * 1e6 / tris,
                    cpuMed > 0 ? cgalCpuMed / cpuMed : 0.0);
    }
    return 0;
}
