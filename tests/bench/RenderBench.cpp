// The sound-wavefront benchmark: a 40 x 40 m lit floor with 8 point lights seen
// from above at 1280x720; 64 wavefront sources at seeded random positions, waves at 8 m/s, a
// 0.25 s waveform (a 2 m ring), audible to 10 m, start times spread over 1.25 s. Frame time
// with (i) the lit shader only and (ii) lit + the 64 sources, over the same camera path and
// the same clock (the sounds' whole life, 0..2.75 s). Goal: (ii) <= 1.3 x (i).
//
// Run with LP_NUM_THREADS=2 (set here when unset). KAGE_BENCH_SMOKE=1 renders a few frames
// at a small size. Also reported: the plain per-fragment loop over every source (reference).
// Experiments: KAGE_BENCH_CELL=metres sets the wavefront grid's cell size, KAGE_BENCH_TIME a
// fixed clock, KAGE_BENCH_ROUNDS the rounds of the printed A/B ratio, KAGE_BENCH_SIZE=WxH.

#include "runtime/geometry/Primitives.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Renderer.h"
#include "tests/render/EglContext.h"

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

using namespace kage;
using namespace kage::render;

namespace {

bool smoke() {
    const char* s = std::getenv("KAGE_BENCH_SMOKE");
    return s && std::string(s) == "1";
}

struct Bench {
    std::unique_ptr<test::EglContext> context;
    io::PackageFileSystem files;
    std::unique_ptr<Renderer> renderer;
    MeshId floor = -1;
    std::vector<Light> lights;
    std::vector<SoundWaveSource> sources;
    int width = 1280, height = 720;
    int frame = 0;
    double cpuMilliseconds = 0; // time inside render() before glFinish, summed
    static constexpr int kPathFrames =
        48; // frames per pass over the camera path and the sounds' life

    Bench() {
        if (smoke()) width = 160, height = 90;
        if (const char* size = std::getenv("KAGE_BENCH_SIZE"))
            std::sscanf(size, "%dx%d", &width, &height);
        context = std::make_unique<test::EglContext>(width, height);
        if (!context->ok()) return;
        files.addRoot(std::string(KAGE_SOURCE_DIR) + "/packages");
        renderer = std::make_unique<Renderer>(files);
        core::Diagnostics d;
        if (!renderer->initialize(d)) {
            std::fprintf(stderr, "%s\n", d.toString().c_str());
            renderer.reset();
            return;
        }
        renderer->resize(width, height);
        if (const char* cell = std::getenv("KAGE_BENCH_CELL"))
            renderer->setSoundGridCellSize(float(std::atof(cell)));
        floor = renderer->uploadMesh(geometry::makeBox({40, 0.1f, 40}));
        std::mt19937 random(2024);
        std::uniform_real_distribution<float> coordinate(-20, 20), start(0, 1.25f);
        for (int i = 0; i < 8; ++i) {
            Light l;
            l.position = {-15 + 10 * float(i % 4), 2.5f, i < 4 ? -8.f : 8.f};
            l.colour = {0.9f, 0.7f + 0.05f * float(i), 0.5f};
            l.intensity = 1.5f;
            l.range = 12;
            lights.push_back(l);
        }
        for (int i = 0; i < 64; ++i) {
            SoundWaveSource s;
            s.position = {coordinate(random), 0.05f, coordinate(random)};
            s.startTime = start(random);
            s.speed = 8;
            s.duration = 0.25f;
            s.range = 10;
            sources.push_back(s);
        }
    }

    /** Camera path: above the floor at 26 m, drifting over it, looking straight down. */
    Camera camera(int f) const {
        float a = float(f % kPathFrames) / float(kPathFrames) * 6.2831853f;
        glm::vec3 target(3 * std::cos(a), 0, 2 * std::sin(a));
        Camera c = Camera::lookAt(target + glm::vec3(0, 26, 0.01f), target);
        c.fieldOfView = 50;
        return c;
    }
    double clock(int f) const {
        if (const char* fixed = std::getenv("KAGE_BENCH_TIME"))
            return std::atof(fixed); // for profiling one moment
        return 2.75 * double(f % kPathFrames) / double(kPathFrames);
    }

    /** What a frame draws besides the wavefront: the benchmark's scene, or one of the floor
     * measurements (same size, same frame loop) that say what this machine can do at all. */
    enum class Scene {
        Stone8Lights, // the benchmark: Stone floor (diffuse, normal, specular maps), 8 lights
        Stone1Light,  // the same floor under one point light
        Plain8Lights, // Lit.kmaterial (no texture fetches) under the 8 lights: MEASURED.md's anchor
        FullScreenQuad, // one unlit full-screen quad (one texture fetch): the floor of any frame
    };
    Scene scene = Scene::Stone8Lights;

    void draw(bool sound, SoundWaveMode mode) {
        renderer->setSoundWaveMode(mode);
        renderer->beginFrame();
        if (scene == Scene::FullScreenQuad) {
            renderer->submit(OverlayQuad{
                {0, 0}, {float(width), float(height)}, "Base/materials/Unlit.kmaterial"});
        } else {
            renderer->submit(DrawItem{floor,
                                      scene == Scene::Plain8Lights
                                          ? "Base/materials/Lit.kmaterial"
                                          : "Base/materials/Stone.kmaterial",
                                      glm::translate(glm::mat4(1), glm::vec3(0, -0.05f, 0))});
            for (std::size_t i = 0; i < (scene == Scene::Stone1Light ? 1 : lights.size()); ++i)
                renderer->submit(lights[i]);
        }
        if (sound)
            for (const SoundWaveSource& s : sources)
                renderer->submit(s);
        core::Diagnostics d;
        auto t0 = std::chrono::steady_clock::now();
        renderer->render(camera(frame), clock(frame), d);
        auto t1 = std::chrono::steady_clock::now();
        glFinish();
        if (!d.empty()) std::fprintf(stderr, "%s\n", d.toString().c_str());
        cpuMilliseconds += std::chrono::duration<double, std::milli>(t1 - t0).count();
        ++frame;
    }
};

Bench& bench() {
    static Bench b;
    return b;
}

void run(benchmark::State& state, bool sound, SoundWaveMode mode) {
    Bench& b = bench();
    if (!b.renderer) {
        state.SkipWithError("no GL 3.3 context (EGL surfaceless)");
        return;
    }
    b.frame = 0;
    b.draw(sound, mode); // warm-up: compiles the program variant
    b.frame = 0;
    long long entries = 0, active = 0;
    b.cpuMilliseconds = 0;
    for (auto _ : state) {
        b.draw(sound, mode);
        entries += b.renderer->statistics().soundGridEntries;
        active += b.renderer->statistics().soundSources;
    }
    state.counters["activeSources"] =
        benchmark::Counter(double(active), benchmark::Counter::kAvgIterations);
    state.counters["cpuMs"] =
        benchmark::Counter(b.cpuMilliseconds, benchmark::Counter::kAvgIterations);
    state.counters["gridEntries"] =
        benchmark::Counter(double(entries), benchmark::Counter::kAvgIterations);
    state.SetLabel(std::to_string(b.width) + "x" + std::to_string(b.height));
}

void BM_LitOnly(benchmark::State& state) {
    run(state, false, SoundWaveMode::Culled);
}
void BM_LitPlus64Wavefronts(benchmark::State& state) {
    run(state, true, SoundWaveMode::Culled);
}
void BM_LitPlus64WavefrontsPlainLoop(benchmark::State& state) {
    run(state, true, SoundWaveMode::Reference);
}

/**
 * The headline figure. The machines are shared and noisy, so (i) and (ii) are timed
 * back to back for the same camera position and clock, frame by frame along the path, for
 * several rounds: both see the same load. Printed: the median frame time of each and the
 * median of the per-frame ratios.
 */
void printRatio() {
    Bench& b = bench();
    if (!b.renderer) return;
    int rounds = smoke() ? 1 : 3;
    if (const char* r = std::getenv("KAGE_BENCH_ROUNDS")) rounds = std::atoi(r);
    if (rounds <= 0) return;
    auto timeFrame = [&](int f, bool sound, SoundWaveMode mode) {
        b.frame = f;
        auto t0 = std::chrono::steady_clock::now();
        b.draw(sound, mode);
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
            .count();
    };
    std::vector<double> lit, wave, plain, ratio, plainRatio;
    // The machine's floor, timed alongside (every 4th frame of the first round, right after
    // that frame's lit-only pair): a trivial full-screen shader, the floor under one light,
    // and the 8-light shader without texture maps.
    std::vector<double> quad, oneLight, plain8, quadRatio, oneLightRatio, plain8Ratio;
    auto timeScene = [&](int f, Bench::Scene scene) {
        b.scene = scene;
        double t = timeFrame(f, false, SoundWaveMode::Culled);
        b.scene = Bench::Scene::Stone8Lights;
        return t;
    };
    for (Bench::Scene warm :
         {Bench::Scene::FullScreenQuad, Bench::Scene::Stone1Light, Bench::Scene::Plain8Lights})
        timeScene(0, warm); // compiles those programs
    for (int r = 0; r < rounds; ++r) {
        for (int f = 0; f < Bench::kPathFrames; ++f) {
            // A B B A: both orders, so load drifting during the frame pair biases neither.
            double a = timeFrame(f, false, SoundWaveMode::Culled);
            double c = timeFrame(f, true, SoundWaveMode::Culled);
            double c2 = timeFrame(f, true, SoundWaveMode::Culled);
            double a2 = timeFrame(f, false, SoundWaveMode::Culled);
            lit.push_back((a + a2) / 2);
            wave.push_back((c + c2) / 2);
            ratio.push_back((c + c2) / (a + a2));
            if (r == 0 && f % 4 == 0) {
                double p = timeFrame(f, true, SoundWaveMode::Reference);
                plain.push_back(p);
                plainRatio.push_back(2 * p / (a + a2));
                double q = timeScene(f, Bench::Scene::FullScreenQuad);
                double o = timeScene(f, Bench::Scene::Stone1Light);
                double l = timeScene(f, Bench::Scene::Plain8Lights);
                double a3 = timeFrame(f, false, SoundWaveMode::Culled);
                quad.push_back(q);
                oneLight.push_back(o);
                plain8.push_back(l);
                quadRatio.push_back(q / a3);
                oneLightRatio.push_back(o / a3);
                plain8Ratio.push_back(l / a3);
            }
        }
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    std::printf("\nrender_bench %dx%d, LP_NUM_THREADS=%s, %d frames along the path x %d rounds\n",
                b.width, b.height, std::getenv("LP_NUM_THREADS"), Bench::kPathFrames, rounds);
    std::printf("  (i)  lit only:                      median %8.2f ms/frame\n", median(lit));
    std::printf("  (ii) lit + 64 wavefronts (culled):  median %8.2f ms/frame\n", median(wave));
    std::printf("       lit + 64 wavefronts (plain):   median %8.2f ms/frame\n", median(plain));
    std::printf("  ratio (ii)/(i): median per frame %.3f, of medians %.3f (goal <= 1.3); plain "
                "loop / (i): %.2f\n",
                median(ratio), median(wave) / median(lit), median(plainRatio));
    std::printf("  this machine's floor, same run (ratio to (i) timed next to it):\n");
    std::printf("       full-screen unlit quad:        median %8.2f ms/frame  (%.3f x (i))\n",
                median(quad), median(quadRatio));
    std::printf("       Stone floor, 1 point light:    median %8.2f ms/frame  (%.3f x (i))\n",
                median(oneLight), median(oneLightRatio));
    std::printf("       Lit.kmaterial (no maps), 8 lights: median %6.2f ms/frame  (%.3f x (i))\n",
                median(plain8), median(plain8Ratio));
}

} // namespace

int main(int argc, char** argv) {
    setenv("LP_NUM_THREADS", "2", 0);
    // One iteration is one frame; a run walks the whole camera path (the sounds' whole life).
    int iterations = smoke() ? 2 : Bench::kPathFrames;
    for (auto [name, fn] :
         {std::pair{"BM_LitOnly", &BM_LitOnly},
          std::pair{"BM_LitPlus64Wavefronts", &BM_LitPlus64Wavefronts},
          std::pair{"BM_LitPlus64WavefrontsPlainLoop", &BM_LitPlus64WavefrontsPlainLoop}})
        benchmark::RegisterBenchmark(name, fn)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->Iterations(iterations);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    printRatio();
    benchmark::Shutdown();
    return 0;
}
