// kage::physics::PhysicsWorld against bare Bullet on the same world, in the same run (issue 14,
// item 9): 500 dynamic bodies, 200 static meshes, 100 trigger volumes and 64 character
// controllers stepped at 60 Hz (goal: Kage's step ≤ 1.15× the bare stepSimulation), and a batch
// of 1,000 rays with masks (goal ≤ 1.1×). Prints figures; not a test.
//
// The bare peer is built here with raw Bullet and does the same work as the wrapper: the same
// shapes, filters and solver settings; its characters run the same moves (penetration recovery
// by contact test, step-up, collide-and-slide and step-down convex sweeps, the ground probe ray
// on ledges) and its triggers the same pair processing (ghost candidates, exact GJK overlap,
// sorted enter/leave diff). What it leaves out is the wrapper itself: ids, records, glm
// conversions and the event list. The two are stepped alternately, tick by tick, so a busy
// machine slows both alike; times are thread CPU time.
//
//   bin/bench/kage_physics_benchmark
//   KAGE_BENCH_SMOKE=1 bin/bench/kage_physics_benchmark   (the CTest smoke run: a small world)

#include "BareBulletWorld.h"
#include "Measure.h"

#include "runtime/geometry/Primitives.h"
#include "runtime/physics/PhysicsWorld.h"

#include <BulletCollision/CollisionDispatch/btGhostObject.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <btBulletDynamicsCommon.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <memory>
#include <vector>

using namespace kage;
using namespace kage::physics;
using namespace kage::bench;

namespace {

Spec makeSpec() {
    const bool small = smoke();
    const int statics = small ? 20 : 200, dynamics = small ? 50 : 500;
    const int triggers = small ? 10 : 100, characters = small ? 8 : 64, rays = small ? 100 : 1000;
    const float half = small ? 20.0f : 50.0f;
    Spec s;
    Lcg r;
    s.meshes.push_back(std::make_unique<geometry::Mesh>(geometry::makeBox({1, 1, 1}, 8)));
    s.meshes.push_back(std::make_unique<geometry::Mesh>(geometry::makeBox({1, 1, 1}, 2)));
    s.meshes.push_back(std::make_unique<geometry::Mesh>(geometry::makeSphere(1.0f, 12, 6)));
    s.meshes.push_back(std::make_unique<geometry::Mesh>(geometry::makeSphere(0.3f, 8, 5)));
    const geometry::Mesh* ground = s.meshes[0].get();
    s.statics.push_back({.shape = BodyShape::Mesh,
                         .mesh = ground,
                         .mass = 0,
                         .position = {0, -0.5f, 0},
                         .scale = {2 * half + 10, 1, 2 * half + 10}});
    for (int i = 1; i < statics; ++i) {
        const bool rock = i % 4 == 0;
        const glm::vec3 size{r.range(0.5f, 4), r.range(0.2f, 3), r.range(0.5f, 4)};
        s.statics.push_back(
            {.shape = BodyShape::Mesh,
             .mesh = rock ? s.meshes[2].get() : s.meshes[1].get(),
             .mass = 0,
             .position = {r.range(-half, half), rock ? 0.0f : size.y * 0.5f, r.range(-half, half)},
             .rotation = glm::angleAxis(r.range(0, 3.14f), glm::vec3(0, 1, 0)),
             .scale = rock ? glm::vec3(size.x * 0.5f) : size});
    }
    for (int i = 0; i < dynamics; ++i) {
        const BodyShape shape = BodyShape(i % 4);
        s.dynamics.push_back(
            {.shape = shape,
             .extents = {0.3f, 0.4f, 0.25f},
             .mesh = s.meshes[3].get(),
             .mass = r.range(1, 20),
             .friction = 0.6f,
             .restitution = 0.1f,
             .group = i % 3 ? CollisionGroup::Debris : CollisionGroup::World,
             .position = {r.range(-half, half), r.range(1, 8), r.range(-half, half)},
             .rotation = glm::angleAxis(r.range(0, 3.14f), glm::normalize(glm::vec3(1, 2, 3)))});
    }
    for (int i = 0; i < triggers; ++i)
        s.triggers.push_back({.extents = {r.range(1, 4), 1.5f, r.range(1, 4)},
                              .position = {r.range(-half, half), 1.5f, r.range(-half, half)},
                              .rotation = glm::angleAxis(r.range(0, 3.14f), glm::vec3(0, 1, 0))});
    for (int i = 0; i < characters; ++i)
        s.characters.push_back({{r.range(-half, half), 0.5f, r.range(-half, half)},
                                r.range(1.5f, 4.0f),
                                r.range(0, 6.28f),
                                i == 0 ? CollisionGroup::Player : CollisionGroup::Guard});
    for (int i = 0; i < rays; ++i) {
        const int caster = i % characters;
        const glm::vec3 eye = s.characters[caster].feet + glm::vec3(0, 1.2f, 0);
        const glm::vec3 to{r.range(-half, half), r.range(0.2f, 2.0f), r.range(-half, half)};
        const std::uint32_t mask = i % 2 ? CollisionMask::World : CollisionMask::Solid;
        s.rays.push_back({eye, eye + 25.0f * glm::normalize(to - eye), {.mask = mask}});
        s.rayCaster.push_back(caster);
    }
    return s;
}

// ---------------------------------------------------------------------------------------------
// Kage's side.

struct KageSide {
    PhysicsWorld world;
    std::vector<CharacterId> characters;
    std::vector<Ray> rays;
    std::vector<RayHit> hits;
    std::size_t events = 0;

    explicit KageSide(const Spec& s) {
        for (const BodyDesc& d : s.statics)
            world.addBody(d);
        for (const BodyDesc& d : s.dynamics)
            world.addBody(d);
        for (const TriggerDesc& d : s.triggers)
            world.addTrigger(d);
        for (const CharacterSpec& c : s.characters)
            characters.push_back(world.addCharacter({.group = c.group}, c.feet));
        rays = s.rays;
        for (std::size_t i = 0; i < rays.size(); ++i)
            rays[i].filter.ignore = world.characterBody(characters[s.rayCaster[i]]);
        hits.resize(rays.size());
    }
    void step(const Spec& s, int tick) {
        for (std::size_t i = 0; i < characters.size(); ++i)
            world.moveCharacter(characters[i], wish(s.characters[i], tick), false);
        world.step(kTick);
        events += world.triggerEvents().size();
    }
    int castRays() {
        world.raycastBatch(rays, hits);
        int n = 0;
        for (const RayHit& h : hits)
            n += h.hit;
        return n;
    }
};

struct Samples {
    std::vector<double> kageStep, bareStep, kageRays, bareRays;
    std::size_t kageEvents = 0, bareEvents = 0;
    int kageHits = 0, bareHits = 0;
    float kagePlayerX = 0, barePlayerX = 0;
};

Samples& samples() {
    static Samples s;
    return s;
}

void stepBoth(benchmark::State& state) {
    const Spec spec = makeSpec();
    KageSide kage(spec);
    BareSide bare(spec);
    Samples& out = samples();
    int tick = 0;
    for (auto _ : state) {
        // Alternate which side goes first, so neither always runs on a warm cache.
        double k = 0, b = 0;
        for (int side = 0; side < 2; ++side) {
            const bool kageNow = (side == 0) == (tick % 2 == 0);
            const double t0 = threadSeconds();
            if (kageNow)
                kage.step(spec, tick);
            else
                bare.step(spec, tick);
            (kageNow ? k : b) = threadSeconds() - t0;
        }
        out.kageStep.push_back(k * 1e3);
        out.bareStep.push_back(b * 1e3);
        state.SetIterationTime(k);
        ++tick;
    }
    out.kageEvents = kage.events;
    out.bareEvents = bare.events;
    out.kagePlayerX = kage.world.position(kage.characters[0]).x;
    out.barePlayerX = bare.playerX();
    state.counters["kage_ms"] = median(out.kageStep);
    state.counters["bare_ms"] = median(out.bareStep);
}

void raysBoth(benchmark::State& state) {
    const Spec spec = makeSpec();
    KageSide kage(spec);
    BareSide bare(spec);
    for (int t = 0; t < 120; ++t) { // let things fall first
        kage.step(spec, t);
        bare.step(spec, t);
    }
    Samples& out = samples();
    for (auto _ : state) {
        double t0 = threadSeconds();
        out.kageHits = kage.castRays();
        const double k = threadSeconds() - t0;
        t0 = threadSeconds();
        out.bareHits = bare.castRays(spec);
        const double b = threadSeconds() - t0;
        out.kageRays.push_back(k * 1e3);
        out.bareRays.push_back(b * 1e3);
        state.SetIterationTime(k);
    }
    state.counters["kage_ms"] = median(out.kageRays);
    state.counters["bare_ms"] = median(out.bareRays);
}

} // namespace

int main(int argc, char** argv) {
    const int steps = smoke() ? 20 : 900; // 15 s of play: falling, settling, walking
    const int batches = smoke() ? 5 : 300;
    benchmark::RegisterBenchmark("world_step_60hz/kage_vs_bare", stepBoth)
        ->UseManualTime()
        ->Iterations(steps)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("ray_batch_1000/kage_vs_bare", raysBoth)
        ->UseManualTime()
        ->Iterations(batches)
        ->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();

    const Samples& s = samples();
    const Spec spec = makeSpec();
    std::printf("\nworld: %zu dynamic bodies, %zu static meshes, %zu triggers, %zu characters; "
                "%zu rays per batch (thread CPU time, medians, same run)\n",
                spec.dynamics.size(), spec.statics.size(), spec.triggers.size(),
                spec.characters.size(), spec.rays.size());
    const double ks = median(s.kageStep), bs = median(s.bareStep);
    const double kr = median(s.kageRays), br = median(s.bareRays);
    std::printf("%-22s %10s %10s %8s %6s\n", "", "kage", "bare", "ratio", "goal");
    std::printf("%-22s %8.3fms %8.3fms %7.3fx %5.2fx\n", "step (60 Hz)", ks, bs,
                bs > 0 ? ks / bs : 0.0, 1.15);
    std::printf("%-22s %8.3fms %8.3fms %7.3fx %5.2fx\n", "ray batch", kr, br,
                br > 0 ? kr / br : 0.0, 1.10);
    std::printf("same work: trigger events %zu / %zu, ray hits %d / %d, player x %.6f / %.6f\n",
                s.kageEvents, s.bareEvents, s.kageHits, s.bareHits, double(s.kagePlayerX),
                double(s.barePlayerX));
    return 0;
}
