#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/Project.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/Template.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kage::engine {

/** Registers every module compiled into the engine (Core, Render, Audio, Physics, Gameplay, AI). */
void registerBuiltinModules(scene::Registries& registries);

/** What `kage play --report json` prints. */
struct PlayReport {
    std::string project;
    std::string scene;
    int entities = 0;
    int primaryEntities = 0;
    long long ticks = 0;
    double seconds = 0; // simulated time
    std::map<std::string, int> components;
    std::map<std::string, std::string> agents; // entity → current state of its behaviour table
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
 * A step runs the systems in a fixed order (today: AI think ticks; physics, triggers, audio
 * and particles join with their work); entities created or destroyed during it settle at its
 * end. Loading order: registries (compiled-in modules, then the project's modules), templates of
 * every listed package, the scene (schema and semantic checks), then the entities, primary
 * ones first. A load with any error leaves the engine empty.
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

private:
    /** Makes the entities of a scene already checked. */
    bool instantiate(const scene::SceneDescription& scene, int errorsBefore,
                     core::Diagnostics& diagnostics);
    /** Gives every Agent its compiled behaviour table (each file compiled once). */
    void connectAgents(core::Diagnostics& diagnostics);
    /** Imports every mesh a Mesh component names (its LOD levels too), each file once: a mesh
     *  the importer refuses (not finite, no triangles, not a text file…) refuses the load, as
     *  validate refuses it, instead of failing when the renderer first draws it. */
    void checkMeshAssets(core::Diagnostics& diagnostics) const;
    /** The live entities' Agent components in entity order, rebuilt only when the set of
     *  entities changed (not a scan of every component each step). */
    const std::vector<scene::Component*>& agents();

    io::Project m_project;
    io::PackageFileSystem m_files;
    std::unique_ptr<scene::Registries> m_registries;
    std::unique_ptr<scene::TemplateLibrary> m_templates;
    std::unique_ptr<scene::EntityManager> m_entities;
    scene::SceneDescription m_scene;
    long long m_ticks = 0;
    double m_accumulator = 0;
    std::vector<scene::Component*> m_agents;
    std::uint64_t m_agentsGeneration = ~std::uint64_t(0);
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
