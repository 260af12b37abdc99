// Load, save and validate a generated scene of 10,000 entities from 20 templates.
// Goal (issue 2): each ≤ 300 ms on one core. Prints figures; not a test.

#include "runtime/engine/Engine.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"
#include "runtime/scene/Scene.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

using namespace kage;

namespace {

struct Fixture {
    scene::Registries registries;
    scene::TemplateLibrary templates{registries};
    io::PackageFileSystem files;
    std::string text;
    int entityCount = 0;

    Fixture() {
        engine::registerBuiltinModules(registries);
        files.addRoot(io::dataRoot() + "/packages");
        core::Diagnostics d;
        templates.loadPackages(files, {"Base"}, d);
        const char* parents[] = {"Base/StaticMesh", "Base/Light", "Base/Sound", "Base/TriggerBox",
                                 "Base/PhysicsObject"};
        for (int i = 0; i < 20; ++i) {
            scene::EntityTemplate t;
            t.name = "Bench/T" + std::to_string(i);
            t.parents = {parents[i % 5]};
            t.parentLocations = {{}};
            t.values.push_back({"Transform", "scale", std::to_string(1 + i % 3) + " 1 1", {}});
            templates.put(t);
        }
        bool smoke = std::getenv("KAGE_BENCH_SMOKE") != nullptr;
        entityCount = smoke ? 500 : 10000;
        scene::SceneDescription s;
        s.name = "Bench";
        s.primary.push_back({"priPhysics", "Base/PhysicsWorld", {}, {}, {}});
        for (int i = 0; i < entityCount; ++i) {
            scene::SceneEntity e;
            e.name = "E" + std::to_string(i);
            e.templateName = "Bench/T" + std::to_string(i % 20);
            e.setOverride("Transform", "position",
                          std::to_string(i % 100) + " 0 " + std::to_string(i / 100));
            if (i % 3 == 0) e.setOverride("Transform", "rotation", "0.7071068 0 0.7071068 0");
            s.entities.push_back(std::move(e));
        }
        text = io::writeXml(scene::sceneToXml(s));
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void BM_LoadScene(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        core::Diagnostics d;
        auto document = io::loadKageText(f.text, "bench.kscene", "scene", d);
        auto s = scene::sceneFromXml(*document, d);
        scene::EntityManager entities(f.registries, f.templates);
        entities.instantiate(*s, d);
        if (d.hasErrors() || entities.size() != std::size_t(f.entityCount + 1))
            state.SkipWithError("load failed");
        benchmark::DoNotOptimize(entities.size());
    }
    state.counters["entities"] = f.entityCount;
}

void BM_SaveScene(benchmark::State& state) {
    Fixture& f = fixture();
    core::Diagnostics d;
    auto document = io::loadKageText(f.text, "bench.kscene", "scene", d);
    auto s = scene::sceneFromXml(*document, d);
    for (auto _ : state) {
        std::string text = io::writeXml(scene::sceneToXml(*s));
        if (text != f.text) state.SkipWithError("save is not canonical");
        benchmark::DoNotOptimize(text.data());
    }
}

void BM_ValidateScene(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        core::Diagnostics d;
        auto document = io::loadKageText(f.text, "bench.kscene", "scene", d);
        auto s = scene::sceneFromXml(*document, d);
        scene::checkScene(*s, f.templates, &f.files, d);
        if (d.hasErrors()) state.SkipWithError(d.toString().substr(0, 200).c_str());
    }
}

} // namespace

BENCHMARK(BM_LoadScene)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SaveScene)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ValidateScene)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
    // KAGE_BENCH_SMOKE=1 (the CTest smoke run): a small scene, few iterations.
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i)
        if (std::string(argv[i]) != "--kage-smoke") args.push_back(argv[i]);
    int count = int(args.size());
    benchmark::Initialize(&count, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
