// Load, save and validate a generated scene of 10,000 entities from 20 templates (goal: each
// ≤ 300 ms on one core), and parse 10 MB files of hostile shapes against the scene per byte
// (goal: each ≤ 5× the scene's time per byte; the `x_scene` counter). Prints figures; not a test.

#include "runtime/engine/Engine.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"
#include "runtime/scene/Scene.h"

#include <benchmark/benchmark.h>

#include <chrono>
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
        scene::SceneEntity physics;
        physics.name = "priPhysics";
        physics.templateName = "Base/PhysicsWorld";
        s.primary.push_back(std::move(physics));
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

/** A file of about `bytes` bytes in one of the shapes a hostile or careless input takes. */
std::string hostileFile(int shape, std::size_t bytes) {
    std::string text = "<scene name=\"Hostile\">\n";
    auto fill = [&](const std::string& piece) {
        while (text.size() < bytes)
            text += piece;
    };
    switch (shape) {
    case 0: // one element with an attribute flood (refused past XmlLimits::maxAttributes)
        text += "<entities><entity";
        for (int i = 0; text.size() < bytes; ++i)
            text += " a" + std::to_string(i) + "=\"1\"";
        text += "/></entities>";
        break;
    case 1: // many small elements
        text += "<entities>\n";
        for (int i = 0; text.size() < bytes; ++i)
            text += "    <entity name=\"E" + std::to_string(i) + "\" template=\"Base/Light\"/>\n";
        text += "</entities>";
        break;
    case 2: // long attribute values, each tag just under XmlLimits::maxTagBytes
        text += "<entities>\n";
        while (text.size() < bytes)
            text += "<entity name=\"" + std::string(60000, 'x') + "\" template=\"T\"/>\n";
        text += "</entities>";
        break;
    case 3: // comments
        fill("<!-- a comment that says nothing at all, again and again -->\n");
        break;
    case 4: // deep nesting (refused past XmlLimits::maxDepth)
        fill("<entities>");
        break;
    case 5: // elements at the attribute limit
        text += "<entities>\n";
        while (text.size() < bytes) {
            text += "<entity";
            for (int a = 0; a < io::XmlLimits{}.maxAttributes; ++a)
                text += " a" + std::to_string(a) + "=\"1\"";
            text += "/>\n";
        }
        text += "</entities>";
        break;
    default: // whitespace
        fill("                                                               \n");
        break;
    }
    return text + "\n</scene>\n";
}

const char* kShapeNames[] = {"attribute flood", "small elements", "long values",
                             "comments",        "deep nesting",   "elements at the attribute limit",
                             "whitespace"};

double secondsToLoad(const std::string& text) {
    auto start = std::chrono::steady_clock::now();
    core::Diagnostics d;
    auto document = io::loadKageText(text, "bench.kscene", "scene", d);
    benchmark::DoNotOptimize(document);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** Loading (parse + schema, what validate and play do first) a 10 MB file of one shape, per byte,
 *  against the 10,000-entity scene per byte timed in the same run. */
void BM_ParseHostile(benchmark::State& state) {
    Fixture& f = fixture();
    bool smoke = std::getenv("KAGE_BENCH_SMOKE") != nullptr;
    std::string text = hostileFile(int(state.range(0)), smoke ? (1u << 20) : 10u * (1u << 20));
    state.SetLabel(kShapeNames[state.range(0)]);
    double shapeSeconds = 0, sceneSeconds = 0;
    for (auto _ : state) {
        shapeSeconds += secondsToLoad(text);
        state.PauseTiming();
        sceneSeconds += secondsToLoad(f.text);
        state.ResumeTiming();
    }
    double shapePerByte = shapeSeconds / double(text.size());
    double scenePerByte = sceneSeconds / double(f.text.size());
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
    state.counters["MB"] = double(text.size()) / 1e6;
    state.counters["x_scene"] = shapePerByte / scenePerByte;
}

} // namespace

BENCHMARK(BM_LoadScene)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SaveScene)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ValidateScene)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

BENCHMARK(BM_ParseHostile)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->Iterations(3);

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
