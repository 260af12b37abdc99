// Geometry figures: import of 1M-triangle OBJ and glTF files, adjacency build at 100k and 1M
// triangles (goal: <= 10 ms for 100k on one core), and decimation 100k -> 10k.
// Meshes are generated tori (with UV seams), written to the build folder once per run.
// `--kage-smoke` (the CTest smoke run) shrinks every size so the run takes a moment.

#include "runtime/geometry/Lod.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

using namespace kage;
using namespace kage::geometry;

namespace {

bool g_smoke = false;

/** A torus with about `triangles` triangles (2 * major * minor, major = 2 * minor). */
Mesh torusWith(std::size_t triangles) {
    if (g_smoke) triangles = std::min<std::size_t>(triangles, 2000);
    int minor = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
    return makeTorus(1.0f, 0.3f, 2 * minor, minor);
}

const Mesh& cachedTorus(std::size_t triangles) {
    static std::map<std::size_t, Mesh> cache;
    auto it = cache.find(triangles);
    if (it == cache.end()) it = cache.emplace(triangles, torusWith(triangles)).first;
    return it->second;
}

std::filesystem::path scratch(const std::string& name) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "kage-geometry-bench";
    std::filesystem::create_directories(dir);
    return dir / name;
}

void appendBytes(std::string& s, const void* data, std::size_t n) {
    s.append(static_cast<const char*>(data), n);
}
void appendU32(std::string& s, std::uint32_t v) {
    appendBytes(s, &v, 4);
}

/** A .glb with one mesh (positions, normals, UVs, 32-bit indices). */
std::string makeGlb(const Mesh& m) {
    std::string bin;
    auto add = [&](const void* data, std::size_t bytes) {
        std::size_t offset = bin.size();
        appendBytes(bin, data, bytes);
        while (bin.size() % 4)
            bin += '\0';
        return offset;
    };
    std::size_t n = m.vertexCount();
    std::size_t pos = add(m.positions.data(), n * 12), nrm = add(m.normals.data(), n * 12),
                uv = add(m.uv0.data(), n * 8);
    std::size_t idx = add(m.indices.data(), m.indices.size() * 4);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : m.positions)
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    auto view = [&](std::size_t offset, std::size_t length) {
        return "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
               ",\"byteLength\":" + std::to_string(length) + "}";
    };
    std::string json =
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{"
        "\"mesh\":0}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,\"TEXCOORD_0\":"
        "2},\"indices\":3}]}],"
        "\"buffers\":[{\"byteLength\":" +
        std::to_string(bin.size()) + "}],\"bufferViews\":[" + view(pos, n * 12) + "," +
        view(nrm, n * 12) + "," + view(uv, n * 8) + "," + view(idx, m.indices.size() * 4) +
        "],\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(n) +
        ",\"type\":\"VEC3\",\"min\":[" + std::to_string(lo.x) + "," + std::to_string(lo.y) + "," +
        std::to_string(lo.z) + "],\"max\":[" + std::to_string(hi.x) + "," + std::to_string(hi.y) +
        "," + std::to_string(hi.z) + "]}," +
        "{\"bufferView\":1,\"componentType\":5126,\"count\":" + std::to_string(n) +
        ",\"type\":\"VEC3\"}," +
        "{\"bufferView\":2,\"componentType\":5126,\"count\":" + std::to_string(n) +
        ",\"type\":\"VEC2\"}," +
        "{\"bufferView\":3,\"componentType\":5125,\"count\":" + std::to_string(m.indices.size()) +
        ",\"type\":\"SCALAR\"}]}";
    while (json.size() % 4)
        json += ' ';
    std::string glb;
    appendU32(glb, 0x46546C67);
    appendU32(glb, 2);
    appendU32(glb, static_cast<std::uint32_t>(28 + json.size() + bin.size()));
    appendU32(glb, static_cast<std::uint32_t>(json.size()));
    appendU32(glb, 0x4E4F534A);
    glb += json;
    appendU32(glb, static_cast<std::uint32_t>(bin.size()));
    appendU32(glb, 0x004E4942);
    glb += bin;
    return glb;
}

const std::filesystem::path& objFile() {
    static std::filesystem::path path = [] {
        std::filesystem::path p = scratch(g_smoke ? "torus_smoke.obj" : "torus_1m.obj");
        std::ofstream(p) << writeObj(cachedTorus(1000000));
        return p;
    }();
    return path;
}

const std::filesystem::path& glbFile() {
    static std::filesystem::path path = [] {
        std::filesystem::path p = scratch(g_smoke ? "torus_smoke.glb" : "torus_1m.glb");
        std::ofstream(p, std::ios::binary) << makeGlb(cachedTorus(1000000));
        return p;
    }();
    return path;
}

void importFile(benchmark::State& state, const std::filesystem::path& path) {
    std::size_t triangles = 0;
    for (auto _ : state) {
        core::Diagnostics d;
        std::optional<Mesh> m = importMesh(path, d);
        if (!m) {
            state.SkipWithError(d.toString().c_str());
            return;
        }
        triangles = m->triangleCount();
        benchmark::DoNotOptimize(m->indices.data());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}

void BM_ImportObj1M(benchmark::State& state) {
    importFile(state, objFile());
}
void BM_ImportGlb1M(benchmark::State& state) {
    importFile(state, glbFile());
}

void BM_Adjacency(benchmark::State& state) {
    const Mesh& m = cachedTorus(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        Topology t = Topology::build(m);
        benchmark::DoNotOptimize(t.edgeCount());
    }
    state.counters["triangles"] = static_cast<double>(m.triangleCount());
    state.counters["vertices"] = static_cast<double>(m.vertexCount());
}

void BM_Decimate100kTo10k(benchmark::State& state) {
    const Mesh& m = cachedTorus(100000);
    std::size_t reached = 0;
    float error = 0;
    for (auto _ : state) {
        LodLevel level = generateLod(m, {.targetTriangles = m.triangleCount() / 10});
        reached = level.mesh.triangleCount();
        error = level.geometricError;
    }
    state.counters["input"] = static_cast<double>(m.triangleCount());
    state.counters["reached"] = static_cast<double>(reached);
    state.counters["error"] = error;
}

} // namespace

BENCHMARK(BM_ImportObj1M)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ImportGlb1M)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Adjacency)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Decimate100kTo10k)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--kage-smoke") == 0)
            g_smoke = true;
        else
            args.push_back(argv[i]);
    }
    if (const char* smoke = std::getenv("KAGE_BENCH_SMOKE");
        smoke && *smoke && std::strcmp(smoke, "0") != 0)
        g_smoke = true;
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
