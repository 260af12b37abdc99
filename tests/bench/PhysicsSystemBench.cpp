// gameplay::PhysicsSystem against bare Bullet on the same world, in the same run (issue 14,
// item 9): 500 dynamic bodies, 200 static meshes, 100 trigger volumes and 64 character
// controllers, each an entity made through the engine's EntityManager from the Base and
// Reference templates, stepped at 60 Hz. The system's step (component sync: Transforms read for
// edits, moved bodies written back; then PhysicsWorld::step) against bare Bullet's
// stepSimulation doing the same physical work (tests/bench/BareBulletWorld.h: the same
// characters' moves and trigger pair processing), goal ≤ 1.15×; and a batch of 1,000 rays with
// masks through the system's world against the same rays in bare Bullet, goal ≤ 1.1×. The two
// sides are stepped alternately, tick by tick, so a busy machine slows both alike; times are
// thread CPU time. Prints figures; not a test.
//
//   bin/bench/kage_physics_system_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
//   KAGE_BENCH_SMOKE=1 bin/bench/kage_physics_system_benchmark   (the CTest smoke run)

#include "BareBulletWorld.h"
#include "Measure.h"

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/scene/EntityManager.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>

using namespace kage;
using namespace kage::bench;

namespace {

const char* kBoxMesh = "Base/meshes/unit_box.obj"; // 0.6 x 1.8 x 0.6, its bottom at y = 0
const glm::vec3 kBoxSize{0.6f, 1.8f, 0.6f};
const char* kShapeNames[] = {"box", "sphere", "capsule", "mesh"};

/** The world as data, with every static and mesh body made of the box mesh file the entities
 *  name (imported here for the bare side, by the physics system for Kage's). */
Spec makeSpec(const geometry::Mesh& box) {
    const bool small = smoke();
    const int statics = small ? 20 : 200, dynamics = small ? 50 : 500;
    const int triggers = small ? 10 : 100, characters = small ? 8 : 64, rays = small ? 100 : 1000;
    const float half = small ? 20.0f : 50.0f;
    Spec s;
    Lcg r;
    const float side = 2 * half + 10;
    s.statics.push_back({.shape = BodyShape::Mesh,
                         .mesh = &box,
                         .mass = 0,
                         .position = {0, -1, 0},
                         .scale = glm::vec3(side, 1, side) / kBoxSize});
    for (int i = 1; i < statics; ++i) {
        const glm::vec3 size{r.range(0.5f, 4), r.range(0.2f, 3), r.range(0.5f, 4)};
        s.statics.push_back({.shape = BodyShape::Mesh,
                             .mesh = &box,
                             .mass = 0,
                             .position = {r.range(-half, half), 0, r.range(-half, half)},
                             .rotation = glm::angleAxis(r.range(0, 3.14f), glm::vec3(0, 1, 0)),
                             .scale = size / kBoxSize});
    }
    for (int i = 0; i < dynamics; ++i) {
        const BodyShape shape = BodyShape(i % 4);
        s.dynamics.push_back(
            {.shape = shape,
             .extents = {0.3f, 0.4f, 0.25f},
             .mesh = &box,
             .mass = r.range(1, 20),
             .friction = 0.6f,
             .restitution = 0.1f,
             .group = i % 3 ? CollisionGroup::Debris : CollisionGroup::World,
             .position = {r.range(-half, half), r.range(1, 8), r.range(-half, half)},
             .rotation = glm::angleAxis(r.range(0, 3.14f), glm::normalize(glm::vec3(1, 2, 3))),
             .scale = shape == BodyShape::Mesh ? glm::vec3(0.8f, 0.3f, 0.8f) : glm::vec3(1)});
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
// Kage's side: the same world as entities, stepped by the engine's physics system.

void place(scene::Entity& e, const glm::vec3& position, const glm::quat& rotation,
           const glm::vec3& scale) {
    scene::Component* t = e.component("Transform");
    t->set("position", position);
    t->set("rotation", rotation);
    t->set("scale", scale);
}

scene::Entity& makeBody(scene::EntityManager& entities, const BodyDesc& d, int i) {
    const bool isStatic = d.mass == 0.0f;
    scene::Entity& e = entities.create(isStatic ? "Base/StaticGeometry" : "Base/PhysicsObject",
                                       (isStatic ? "Static" : "Body") + std::to_string(i));
    place(e, d.position, d.rotation, d.scale);
    e.component("Mesh")->set("mesh", core::AssetPath{kBoxMesh});
    if (isStatic) return e;
    scene::Component* body = e.component("RigidBody");
    body->set("shape", core::EnumValue{kShapeNames[int(d.shape)]});
    body->set("extents", d.extents);
    body->set("mass", double(d.mass));
    body->set("friction", double(d.friction));
    body->set("restitution", double(d.restitution));
    body->set("collisionGroup",
              core::EnumValue{d.group == CollisionGroup::World ? "world" : "debris"});
    return e;
}

struct KageSide {
    engine::Engine engine;
    gameplay::PhysicsSystem* physics = nullptr;
    std::vector<CharacterId> characters;
    std::vector<Ray> rays;
    std::vector<RayHit> hits;
    std::size_t events = 0;
    long long tick = 0;

    KageSide() {
        core::Diagnostics d;
        // The project's templates and files with an empty scene, then the world made as entities.
        scene::SceneDescription empty;
        empty.name = "Bench";
        if (!engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight",
                                "Reference/scenes/WorldFall.kscene", d) ||
            !engine.loadScene(empty, d))
            throw std::runtime_error(d.toString());
        physics = engine.physics();
    }
    void build(const Spec& s) {
        scene::EntityManager& entities = engine.entities();
        int i = 0;
        for (const BodyDesc& d : s.statics)
            makeBody(entities, d, i++);
        for (const BodyDesc& d : s.dynamics)
            makeBody(entities, d, i++);
        for (const TriggerDesc& d : s.triggers) {
            scene::Entity& e = entities.create("Base/TriggerBox", "Trigger" + std::to_string(i++));
            place(e, d.position, d.rotation, glm::vec3(1));
            e.component("Trigger")->set("extents", d.extents);
            e.component("Trigger")->set("filter", core::EnumValue{"any"}); // every solid group
        }
        std::vector<scene::Entity*> made;
        for (const CharacterSpec& c : s.characters) {
            const bool player = c.group == CollisionGroup::Player;
            scene::Entity& e = entities.create(player ? "Reference/Walker" : "Reference/Watchman",
                                               "Character" + std::to_string(i++));
            place(e, c.feet, glm::quat(1, 0, 0, 0), glm::vec3(1));
            made.push_back(&e);
        }
        scene::WorldContext world = context();
        core::Diagnostics d;
        physics->load(world, d); // every body made now, outside the timed steps
        if (d.hasErrors()) throw std::runtime_error(d.toString());
        for (scene::Entity* e : made)
            characters.push_back(physics->characterOf(*e));
        rays = s.rays;
        for (std::size_t r = 0; r < rays.size(); ++r)
            rays[r].filter.ignore = physics->world().characterBody(characters[s.rayCaster[r]]);
        hits.resize(rays.size());
    }
    scene::WorldContext context() {
        return {
            engine.entities(), engine.files(), engine.project(), engine.scene(), kTick, tick, 0};
    }
    void step(const Spec& s, int t) {
        for (std::size_t i = 0; i < characters.size(); ++i)
            physics->world().moveCharacter(characters[i], wish(s.characters[i], t), false);
        scene::WorldContext world = context();
        physics->step(world);
        events += physics->world().triggerEvents().size();
        ++tick;
    }
    int castRays() {
        physics->world().raycastBatch(rays, hits);
        int n = 0;
        for (const RayHit& h : hits)
            n += h.hit;
        return n;
    }
};

/** One world for the whole run: entities, meshes and both sides. */
struct Bench {
    std::optional<geometry::Mesh> box;
    Spec spec;
    KageSide kage;
    std::unique_ptr<BareSide> bare;

    Bench() {
        core::Diagnostics d;
        box = geometry::importMesh(kage.engine.files().resolve(kBoxMesh), d, kBoxMesh);
        if (!box) throw std::runtime_error(d.toString());
        spec = makeSpec(*box);
        kage.build(spec);
        bare = std::make_unique<BareSide>(spec);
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
    Bench b;
    Samples& out = samples();
    out.kageStep.clear();
    out.bareStep.clear();
    int tick = 0;
    for (auto _ : state) {
        // Alternate which side goes first, so neither always runs on a warm cache.
        double k = 0, bare = 0;
        for (int side = 0; side < 2; ++side) {
            const bool kageNow = (side == 0) == (tick % 2 == 0);
            const double t0 = threadSeconds();
            if (kageNow)
                b.kage.step(b.spec, tick);
            else
                b.bare->step(b.spec, tick);
            (kageNow ? k : bare) = threadSeconds() - t0;
        }
        out.kageStep.push_back(k * 1e3);
        out.bareStep.push_back(bare * 1e3);
        state.SetIterationTime(k);
        ++tick;
    }
    out.kageEvents = b.kage.events;
    out.bareEvents = b.bare->events;
    out.kagePlayerX = b.kage.physics->world().position(b.kage.characters[0]).x;
    out.barePlayerX = b.bare->playerX();
    const double ks = median(out.kageStep), bs = median(out.bareStep);
    state.counters["kage_ms"] = ks;
    state.counters["bare_ms"] = bs;
    state.counters["ratio"] = bs > 0 ? ks / bs : 0.0;
}

void raysBoth(benchmark::State& state) {
    Bench b;
    for (int t = 0; t < 120; ++t) { // let things fall first
        b.kage.step(b.spec, t);
        b.bare->step(b.spec, t);
    }
    Samples& out = samples();
    out.kageRays.clear();
    out.bareRays.clear();
    for (auto _ : state) {
        double t0 = threadSeconds();
        out.kageHits = b.kage.castRays();
        const double k = threadSeconds() - t0;
        t0 = threadSeconds();
        out.bareHits = b.bare->castRays(b.spec);
        const double bare = threadSeconds() - t0;
        out.kageRays.push_back(k * 1e3);
        out.bareRays.push_back(bare * 1e3);
        state.SetIterationTime(k);
    }
    const double kr = median(out.kageRays), br = median(out.bareRays);
    state.counters["kage_ms"] = kr;
    state.counters["bare_ms"] = br;
    state.counters["ratio"] = br > 0 ? kr / br : 0.0;
}

} // namespace

int main(int argc, char** argv) {
    const int steps = smoke() ? 20 : 900; // 15 s of play: falling, settling, walking
    const int batches = smoke() ? 5 : 300;
    benchmark::RegisterBenchmark("system_step_60hz/kage_vs_bare", stepBoth)
        ->UseManualTime()
        ->Iterations(steps)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("system_ray_batch_1000/kage_vs_bare", raysBoth)
        ->UseManualTime()
        ->Iterations(batches)
        ->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();

    const Samples& s = samples();
    std::printf("\nentities: %d dynamic bodies, %d static meshes, %d triggers, %d characters; "
                "%d rays per batch (thread CPU time, medians of the last run)\n",
                smoke() ? 50 : 500, smoke() ? 20 : 200, smoke() ? 10 : 100, smoke() ? 8 : 64,
                smoke() ? 100 : 1000);
    const double ks = median(s.kageStep), bs = median(s.bareStep);
    const double kr = median(s.kageRays), br = median(s.bareRays);
    std::printf("%-22s %10s %10s %8s %6s\n", "", "kage", "bare", "ratio", "goal");
    std::printf("%-22s %8.3fms %8.3fms %7.3fx %5.2fx\n", "system step (60 Hz)", ks, bs,
                bs > 0 ? ks / bs : 0.0, 1.15);
    std::printf("%-22s %8.3fms %8.3fms %7.3fx %5.2fx\n", "ray batch", kr, br,
                br > 0 ? kr / br : 0.0, 1.10);
    std::printf("same work: trigger events %zu / %zu, ray hits %d / %d, player x %.6f / %.6f\n",
                s.kageEvents, s.bareEvents, s.kageHits, s.bareHits, double(s.kagePlayerX),
                double(s.barePlayerX));
    return 0;
}
