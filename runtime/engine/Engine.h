#pragma once

#include "runtime/core/Error.h"
#include "runtime/gameplay/Session.h"
#include "runtime/io/Project.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/System.h"
#include "runtime/scene/Template.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kage::gameplay {
class PhysicsSystem;
class InputSystem;
} // namespace kage::gameplay

namespace kage::render {
class ParticleWorld;
}

namespace kage::engine {

class ParticleStage;

/** Registers every module compiled into the engine (Core, Render, Audio, Physics, Gameplay, AI). */
void registerBuiltinModules(scene::Registries& registries);

/** An entity with a Transform, where it is now (the debug queries). */
struct EntityState {
    std::string name;
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

/** An agent's behaviour state now: current, previous and global state names ("" for none). */
struct AgentState {
    std::string name;
    std::string state;
    std::string previousState;
    std::string globalState;
    glm::vec3 position{0.0f};
};

/** The player: the entity with the PlayerController component (none: `present` false). */
struct PlayerState {
    bool present = false;
    std::string name;
    glm::vec3 position{0.0f};
    float health = 0.0f;
    float maxHealth = 0.0f;
    bool dead = false;
};

/** What `kage play --report json` prints (docs/architecture.md, "kage play"). */
struct PlayReport {
    std::string project;
    std::string scene;
    int entities = 0;
    int primaryEntities = 0;
    long long ticks = 0;
    double seconds = 0; // simulated time
    std::uint64_t seed = 0;
    std::map<std::string, int> components;
    PlayerState player;
    std::vector<AgentState> agents; // by entity name
    std::vector<gameplay::TriggerRecord> triggers;
    std::vector<std::string> pickups;
    gameplay::ScoreState score;
    std::optional<std::string> ended;
    std::uint64_t hash = 0;
    std::vector<core::Diagnostic> errors;

    std::string toJson() const;
};

/**
 * The one façade hosts use (`kage play`, the studio's play-in-editor): load a project and a
 * scene, then tick fixed steps.
 * \code
 * kage::engine::Engine engine;
 * core::Diagnostics diagnostics;
 * if (engine.loadProject("projects/SilenceOfNight", "", diagnostics)) {
 *     for (int i = 0; i < 600; ++i) engine.step();
 * }
 * \endcode
 * A step runs the engine's systems (scene::System) in this order, once each:
 *
 * | stage    | system                 | what it does                                          |
 * |----------|------------------------|-------------------------------------------------------|
 * | input    | gameplay::InputSystem  | the actions of this tick into Session::actions         |
 * | gameplay | gameplay::PlayerSystem | the player controller                                  |
 * |          | gameplay::RulesSystem  | death, pickups, score, mission end (docs/gameplay.md)  |
 * | physics  | gameplay::PhysicsSystem| bodies, characters, Bullet step, transforms written back|
 * | triggers | gameplay::TriggerSystem| enter/leave of trigger volumes, their commands, the log,|
 * |          |                        | floorboard creaks and footsteps                        |
 * | AI       | ai::AgentSystem        | think ticks of every Agent                             |
 * | audio    | (joins with sound)     |                                                        |
 * | particles| engine::ParticleStage  | particle systems of ParticleSystem components simulated |
 *
 * The order is the list makeSystems() builds, nothing else; entities created or destroyed
 * during a step settle at its end. After the systems, the step folds every entity's transform
 * and the step's events into the run's hash (PlayReport::hash). Loading order: registries
 * (compiled-in modules, then the project's modules), templates of every listed package, the scene
 * (schema and semantic checks), then the entities, primary ones first. A load with any error leaves
 * the engine empty.
 */
class Engine {
public:
    Engine();
    ~Engine();

    /** PROJECT is a .kproject or its folder; an empty `scenePath` means the start scene.
     *  scene::checkProject decides what is refused before any entity is made. */
    bool loadProject(const std::string& project, const std::string& scenePath,
                     core::Diagnostics& diagnostics);
    /** Plays a copy of a scene the host already holds (the studio's open document). */
    bool loadScene(const scene::SceneDescription& scene, core::Diagnostics& diagnostics);

    /** Advances by `dt` seconds of real time, running as many fixed steps as fit. */
    void tick(double dt);
    /** Runs one fixed step: entities' deferred changes settle at its end. */
    void step();

    double fixedStep() const { return 1.0 / m_project.fixedStepRate; }
    long long ticks() const { return m_ticks; }
    double simulatedSeconds() const { return double(m_ticks) * fixedStep(); }

    const io::Project& project() const { return m_project; }
    const io::PackageFileSystem& files() const { return m_files; }
    scene::Registries& registries() { return *m_registries; }
    scene::TemplateLibrary& templates() { return *m_templates; }
    scene::EntityManager& entities() { return *m_entities; }
    const scene::SceneDescription& scene() const { return m_scene; }

    PlayReport report() const;

    // ---- debug queries: what `kage play --report` and the studio's play view read ----
    /** Every entity with a Transform, in entity order. */
    std::vector<EntityState> entityStates() const;
    /** Every agent with a behaviour table, by entity name. */
    std::vector<AgentState> agentStates() const;
    PlayerState playerState() const;
    /** The session: actions, the trigger log, noises, pickups, score, the end. */
    const gameplay::Session& session() const { return m_session; }
    gameplay::Session& session() { return m_session; }
    /** The physics stage (bodies, characters, trigger volumes, queries); null before a load. */
    gameplay::PhysicsSystem* physics() const { return m_physics; }
    /** The particle systems the particles stage simulates (engine::View draws them); null before
     *  a load. */
    const render::ParticleWorld* particles() const;
    /** The input system (the first stage) of the loaded scene, where hosts set live input or a
     *  script; null before the first load, and a new one after each load. */
    gameplay::InputSystem* input() const { return m_input; }
    /** The systems in the order they step. */
    const std::vector<std::unique_ptr<scene::System>>& systems() const { return m_systems; }
    /** The run's hash so far: every tick's transforms and events (same input ⇒ same hash). */
    std::uint64_t hash() const { return m_hash; }

    /** The seed of the run's randomness (`kage play --seed`); set before loading. */
    void setSeed(std::uint64_t seed) { m_seed = seed; }
    std::uint64_t seed() const { return m_seed; }
    /** Where the session's statistics go when the mission ends (gameplay::writeStatistics). */
    void setStatisticsFile(std::string path) { m_statisticsFile = std::move(path); }

private:
    /** The systems of a step, in their documented order. */
    void makeSystems();
    /** Folds this step's transforms and events into m_hash. */
    void hashStep();
    /** Makes the entities of a scene already checked. */
    bool instantiate(const scene::SceneDescription& scene, int errorsBefore,
                     core::Diagnostics& diagnostics);
    /** Imports every mesh a Mesh component names (its LOD levels too), each file once: a mesh
     *  the importer refuses (not finite, no triangles, not a text file…) refuses the load, as
     *  validate refuses it, instead of failing when the renderer first draws it. */
    void checkMeshAssets(core::Diagnostics& diagnostics) const;
    scene::WorldContext worldContext();

    io::Project m_project;
    io::PackageFileSystem m_files;
    std::unique_ptr<scene::Registries> m_registries;
    std::unique_ptr<scene::TemplateLibrary> m_templates;
    std::unique_ptr<scene::EntityManager> m_entities;
    scene::SceneDescription m_scene;
    long long m_ticks = 0;
    double m_accumulator = 0;
    std::uint64_t m_seed = 0;
    std::uint64_t m_hash = 0;
    std::size_t m_hashedTriggers = 0; // trigger log records already in m_hash
    gameplay::Session m_session;
    std::string m_statisticsFile; // read by gameplay::RulesSystem when the mission ends
    std::vector<std::unique_ptr<scene::System>> m_systems;
    gameplay::InputSystem* m_input = nullptr;     // one of m_systems
    gameplay::PhysicsSystem* m_physics = nullptr; // one of m_systems
    ParticleStage* m_particles = nullptr;         // one of m_systems
};

/**
 * Loads registries and templates for a project without a scene: what `kage validate --project`
 * needs to check files. scene::loadProjectContext with the engine's compiled-in modules
 * (registerBuiltinModules); hosts that must not link the engine (the studio's document) call
 * that one with the registration their own host gives them. Returns false when the project
 * itself is broken.
 */
bool loadProjectContext(const std::string& project, io::Project& out, scene::Registries& registries,
                        scene::TemplateLibrary& templates, core::Diagnostics& diagnostics);

/**
 * Whether `kage play` would play a project's scene (`scenePath`, empty for the start scene),
 * decided without playing it: an Engine loads it (scene::checkProject, then the entities and
 * their behaviour tables) and is thrown away. `kage validate`
 * calls it for every .kproject it checks, so validate and play refuse the same inputs with the
 * same first located error.
 */
bool checkProject(const std::string& project, const std::string& scenePath,
                  core::Diagnostics& diagnostics);

} // namespace kage::engine
