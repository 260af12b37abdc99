#pragma once

#include "runtime/core/Error.h"

#include <cstdint>
#include <string_view>

namespace kage::io {
class PackageFileSystem;
struct Project;
} // namespace kage::io

namespace kage::scene {

class EntityManager;
struct SceneDescription;

/** What every system of a running world sees: the entities, the files of the project's
 *  packages, the project, the fixed step and which step is running. */
struct WorldContext {
    EntityManager& entities;
    const io::PackageFileSystem& files;
    const io::Project& project;
    const SceneDescription& scene; // what the entities were made from (for locations)
    double fixedStep = 1.0 / 60.0; // seconds
    long long tick = 0;            // the step being run (0 for the first), or the next one in load
    std::uint64_t seed = 0;        // the run's seed (`kage play --seed`): the only randomness
};

/**
 * One stage of the engine's fixed step. The engine runs its systems in one documented order
 * (runtime/engine/Engine.h: input → gameplay → physics → triggers → AI → audio → particles),
 * each system's step() once per tick, between EntityManager::beginTick and endTick, so the
 * entities a step creates or destroys join and leave at the end of the tick.
 *
 * A system keeps what it derives from components (bodies, characters, volumes) keyed by
 * Entity::serial(), and follows EntityManager::generation() to notice entities that came or went.
 */
class System {
public:
    virtual ~System() = default;
    virtual std::string_view name() const = 0;
    /** After the scene's entities are made, before the first step. Errors refuse the load. */
    virtual void load(WorldContext& /*world*/, core::Diagnostics& /*diagnostics*/) {}
    /** One fixed step of world.fixedStep seconds. */
    virtual void step(WorldContext& world) = 0;
    /** The world is being emptied (a new load, the engine going away): forget every entity. */
    virtual void clear() {}
};

} // namespace kage::scene
