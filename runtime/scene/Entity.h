#pragma once

#include "runtime/core/Property.h"
#include "runtime/scene/Event.h"
#include "runtime/scene/Registry.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {

class Entity;
class EntityManager;

/**
 * An instance of a component type inside an entity. It holds one value per property of its
 * type, in the type's order. Subclasses (registered with ComponentTypeBuilder::instances<T>())
 * add behaviour: they read their properties with value<T>() and react to edits in
 * onPropertyChanged. Order of calls: construction, values set, onCreate() once the entity is
 * complete, onPropertyChanged() for each later edit, onDestroy() before removal.
 */
class Component {
public:
    virtual ~Component() = default;

    const ComponentType& type() const { return *m_type; }
    const std::string& name() const { return m_name; }
    Entity& entity() const { return *m_entity; }

    const core::PropertyValue& get(std::string_view property) const;
    const core::PropertyValue& get(int index) const { return m_values.at(std::size_t(index)); }
    /** Sets a value (already of the property's type) and calls onPropertyChanged. */
    void set(std::string_view property, core::PropertyValue value);
    void set(int index, core::PropertyValue value);

    /** Typed read: value<double>("range"), value<glm::vec3>("position"). Throws on a type mismatch.
     */
    template <class T> const T& value(std::string_view property) const {
        return std::get<T>(get(property));
    }

    virtual void onCreate() {}
    virtual void onPropertyChanged(int /*index*/) {}
    virtual void onDestroy() {}

private:
    friend class EntityManager;
    const ComponentType* m_type = nullptr;
    std::string m_name;
    Entity* m_entity = nullptr;
    std::vector<core::PropertyValue> m_values;
};

/**
 * A named object of the game world, made entirely of components (the thesis's 1.3.5). Entities
 * live in an EntityManager, which gives them unique names.
 */
class Entity {
public:
    const std::string& name() const { return m_name; }
    const std::string& templateName() const { return m_template; }
    bool isPrimary() const { return m_primary; }
    bool isPendingDestroy() const { return m_pendingDestroy; }
    /** Unique among the entities one EntityManager made (names are handed out again after a
     *  destroy; serials never are): what systems key per-entity state by. 0 before it is added. */
    std::uint64_t serial() const { return m_serial; }

    Component* component(std::string_view componentName) const;
    template <class T> T* component(std::string_view componentName) const {
        return dynamic_cast<T*>(component(componentName));
    }
    /** The first component of class T (a registered instances<T>() type, or a base of one), or
     *  null: `entity.find<ai::Agent>()`. */
    template <class T> T* find() const {
        for (const auto& c : m_components)
            if (auto* typed = dynamic_cast<T*>(c.get())) return typed;
        return nullptr;
    }
    /** The first component of a type, or null. */
    Component* componentOfType(std::string_view typeName) const;
    const std::vector<std::unique_ptr<Component>>& components() const { return m_components; }
    std::vector<std::string> componentNames() const;

    EventBus& events() { return m_events; }
    EntityManager& manager() const { return *m_manager; }

private:
    friend class EntityManager;
    std::string m_name;
    std::string m_template;
    bool m_primary = false;
    bool m_pendingDestroy = false;
    std::uint64_t m_serial = 0;
    EntityManager* m_manager = nullptr;
    std::vector<std::unique_ptr<Component>> m_components;
    EventBus m_events;
};

} // namespace kage::scene
