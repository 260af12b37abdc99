#pragma once

#include "runtime/core/Error.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/Event.h"
#include "runtime/scene/Scene.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {

/** Events the manager sends on its global bus. */
struct EntityCreated {
    Entity* entity;
};
struct EntityDestroyed {
    std::string name;
};

/**
 * Owns the live entities of one world and gives each a unique name (the thesis's 1.3.5).
 * Entities are built from templates (resolved by a TemplateLibrary) plus a scene entity's
 * overrides. During a tick (between beginTick and endTick) creation and destruction are
 * deferred: new entities join and doomed ones leave at endTick, so systems can iterate safely.
 */
class EntityManager {
public:
    EntityManager(const Registries& registries, const TemplateLibrary& templates);
    ~EntityManager();
    EntityManager(const EntityManager&) = delete;
    EntityManager& operator=(const EntityManager&) = delete;

    /**
     * Creates an entity from a scene entity (its template and overrides). Throws core::Error
     * (located) when the name is taken, the template is unknown or a value does not parse.
     */
    Entity& create(const SceneEntity& description, bool primary = false);
    /** Creates an entity of a template with no overrides; a free name is derived when taken. */
    Entity& create(std::string_view templateName, std::string_view name);
    /** Instantiates every entity of a scene, primary ones first. Problems go to diagnostics. */
    void instantiate(const SceneDescription& scene, core::Diagnostics& diagnostics);

    void destroy(std::string_view name);
    void clear();

    Entity* find(std::string_view name) const;
    /** Live entities, in creation order (pending creations excluded). */
    std::vector<Entity*> entities() const;
    std::size_t size() const { return m_order.size(); }
    std::vector<std::string> names() const;
    /** A name not in use: `base`, else `base_2`, `base_3`, ... */
    std::string uniqueName(std::string_view base) const;

    void beginTick();
    void endTick();
    bool inTick() const { return m_inTick; }

    EventBus& events() { return m_events; }
    const Registries& registries() const { return *m_registries; }
    const TemplateLibrary& templates() const { return *m_templates; }

    /** Changes whenever an entity is added or removed (an entity's components are fixed at
     *  creation), so systems can keep lists of the components they run and rebuild them only
     *  when it moves. */
    std::uint64_t generation() const { return m_generation; }

    /** Number of components per type name, over live entities. */
    std::map<std::string, int> componentCounts() const;

private:
    Entity& build(const std::string& name, const std::string& templateName,
                  const std::vector<ComponentDecl>& components,
                  const std::map<std::string, ValueDecl>& values, const SceneEntity* scene,
                  bool primary);
    void add(std::unique_ptr<Entity> entity);
    void remove(std::string_view name);

    const Registries* m_registries;
    const TemplateLibrary* m_templates;
    std::map<std::string, std::unique_ptr<Entity>, std::less<>> m_entities;
    std::vector<Entity*> m_order;
    std::vector<std::unique_ptr<Entity>> m_pendingCreate;
    std::vector<std::string> m_pendingDestroy;
    bool m_inTick = false;
    std::uint64_t m_generation = 0;
    std::uint64_t m_lastSerial = 0;
    EventBus m_events;
};

} // namespace kage::scene
