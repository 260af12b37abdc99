#include "runtime/scene/EntityManager.h"

#include "runtime/core/Text.h"

#include <algorithm>

namespace kage::scene {

EntityManager::EntityManager(const Registries& registries, const TemplateLibrary& templates)
    : m_registries(&registries), m_templates(&templates) {}

EntityManager::~EntityManager() {
    clear();
}

std::string EntityManager::uniqueName(std::string_view base) const {
    auto taken = [&](const std::string& name) {
        if (m_entities.count(name)) return true;
        for (const auto& pending : m_pendingCreate)
            if (pending->name() == name) return true;
        return false;
    };
    std::string name(base.empty() ? "Entity" : base);
    if (!taken(name)) return name;
    for (int i = 2;; ++i) {
        std::string candidate = name + "_" + std::to_string(i);
        if (!taken(candidate)) return candidate;
    }
}

Entity& EntityManager::build(const std::string& name, const std::string& templateName,
                             const std::vector<ComponentDecl>& components,
                             const std::map<std::string, ValueDecl>& values,
                             const SceneEntity* scene, bool primary) {
    auto entity = std::make_unique<Entity>();
    entity->m_name = name;
    entity->m_template = templateName;
    entity->m_primary = primary;
    entity->m_manager = this;
    const PropertyTypeRegistry& types = m_registries->propertyTypes;
    for (const ComponentDecl& decl : components) {
        const ComponentType* type = m_registries->componentTypes.find(decl.type);
        if (!type)
            throw core::Error(
                decl.where, "unknown component type `" + decl.type + "`" +
                                core::didYouMean(decl.type, m_registries->componentTypes.names()));
        std::unique_ptr<Component> component =
            type->create ? type->create() : std::make_unique<Component>();
        component->m_type = type;
        component->m_name = decl.name;
        component->m_entity = entity.get();
        component->m_values.reserve(type->properties.size());
        for (const PropertyDesc& p : type->properties)
            component->m_values.push_back(p.defaultValue);
        entity->m_components.push_back(std::move(component));
    }
    for (const auto& [key, decl] : values) {
        Component* component = entity->component(decl.component);
        if (!component)
            throw core::Error(decl.where,
                              "entity `" + name + "` has no component `" + decl.component + "`" +
                                  core::didYouMean(decl.component, entity->componentNames()));
        const ComponentType& type = component->type();
        int index = type.propertyIndex(decl.property);
        if (index < 0)
            throw core::Error(
                decl.where, "component type `" + type.name + "` has no property `" + decl.property +
                                "`" + core::didYouMean(decl.property, type.propertyNames()));
        const PropertyDesc& desc = type.properties[std::size_t(index)];
        std::string error;
        auto value = types.parse(desc.type, decl.text, &error, &desc);
        if (!value) throw core::Error(decl.where, "`" + decl.key() + "`: " + error);
        component->m_values[std::size_t(index)] = std::move(*value);
    }
    // Bound members take their first values before any custom load (whose set() keeps them).
    for (const auto& component : entity->m_components) {
        const auto& properties = component->type().properties;
        for (std::size_t i = 0; i < properties.size(); ++i)
            if (properties[i].store) properties[i].store(*component, component->m_values[i]);
    }
    if (scene) {
        for (const SceneComponent& stored : scene->components) {
            Component* component = entity->component(stored.name);
            if (component && component->type().load &&
                (!stored.custom.children.empty() || !stored.custom.attributes.empty())) {
                core::Diagnostics diagnostics;
                component->type().load(*component, stored.custom, diagnostics);
                if (diagnostics.hasErrors())
                    throw core::Error(diagnostics.items().front().location,
                                      diagnostics.items().front().message);
            }
        }
    }
    Entity& result = *entity;
    add(std::move(entity));
    return result;
}

Entity& EntityManager::create(const SceneEntity& description, bool primary) {
    if (find(description.name) ||
        std::any_of(m_pendingCreate.begin(), m_pendingCreate.end(),
                    [&](const auto& e) { return e->name() == description.name; }))
        throw core::Error(description.where,
                          "an entity named `" + description.name + "` already exists");
    core::Diagnostics diagnostics;
    std::vector<ComponentDecl> components;
    std::map<std::string, ValueDecl> values;
    if (!description.templateName.empty()) {
        const ResolvedTemplate* resolved =
            m_templates->resolve(description.templateName, diagnostics);
        if (!resolved) {
            core::SourceLocation where = description.where;
            std::string message = diagnostics.empty()
                                      ? "unknown template `" + description.templateName + "`"
                                      : diagnostics.items().front().message;
            throw core::Error(where, message);
        }
        components = resolved->components;
        for (const auto& [key, value] : resolved->values)
            values[key] = value.decl;
    }
    for (const SceneComponent& added : description.components) {
        if (added.type.empty()) continue;
        auto existing = std::find_if(components.begin(), components.end(),
                                     [&](const ComponentDecl& c) { return c.name == added.name; });
        if (existing != components.end())
            throw core::Error(added.where, "component `" + added.name +
                                               "` already comes from template `" +
                                               description.templateName + "`");
        components.push_back({added.name, added.type, added.where});
    }
    for (const ValueDecl& o : description.overrides)
        values[o.key()] = o;
    return build(description.name, description.templateName, components, values, &description,
                 primary);
}

Entity& EntityManager::create(std::string_view templateName, std::string_view name) {
    SceneEntity description;
    description.name = uniqueName(name);
    description.templateName = std::string(templateName);
    return create(description);
}

void EntityManager::instantiate(const SceneDescription& scene, core::Diagnostics& diagnostics) {
    for (int pass = 0; pass < 2; ++pass) {
        const auto& list = pass == 0 ? scene.primary : scene.entities;
        for (const SceneEntity& entity : list) {
            try {
                create(entity, pass == 0);
            } catch (const core::Error& e) {
                diagnostics.add(e.diagnostic());
            }
        }
    }
}

void EntityManager::add(std::unique_ptr<Entity> entity) {
    if (m_inTick) {
        m_pendingCreate.push_back(std::move(entity));
        return;
    }
    Entity* raw = entity.get();
    std::string name = raw->name();
    m_entities.emplace(name, std::move(entity));
    m_order.push_back(raw);
    raw->m_serial = ++m_lastSerial;
    ++m_generation;
    for (const auto& c : raw->components())
        c->onCreate();
    m_events.emit(EntityCreated{raw});
}

void EntityManager::remove(std::string_view name) {
    auto it = m_entities.find(name);
    if (it == m_entities.end()) return;
    Entity* raw = it->second.get();
    for (const auto& c : raw->components())
        c->onDestroy();
    if (!m_order.empty() && m_order.back() == raw)
        m_order.pop_back(); // clear() removes from the back: linear, not quadratic
    else
        m_order.erase(std::remove(m_order.begin(), m_order.end(), raw), m_order.end());
    ++m_generation;
    std::string removed(name);
    m_entities.erase(it);
    m_events.emit(EntityDestroyed{removed});
}

void EntityManager::destroy(std::string_view name) {
    if (m_inTick) {
        if (Entity* e = find(name)) {
            e->m_pendingDestroy = true;
            m_pendingDestroy.emplace_back(name);
        } else {
            std::erase_if(m_pendingCreate, [&](const auto& p) { return p->name() == name; });
        }
        return;
    }
    remove(name);
}

void EntityManager::clear() {
    m_pendingCreate.clear();
    m_pendingDestroy.clear();
    while (!m_order.empty())
        remove(m_order.back()->name());
}

Entity* EntityManager::find(std::string_view name) const {
    auto it = m_entities.find(name);
    return it == m_entities.end() ? nullptr : it->second.get();
}

std::vector<Entity*> EntityManager::entities() const {
    return m_order;
}

std::vector<std::string> EntityManager::names() const {
    std::vector<std::string> names;
    for (const Entity* e : m_order)
        names.push_back(e->name());
    return names;
}

void EntityManager::beginTick() {
    m_inTick = true;
}

void EntityManager::endTick() {
    m_inTick = false;
    auto doomed = std::move(m_pendingDestroy);
    m_pendingDestroy.clear();
    for (const std::string& name : doomed)
        remove(name);
    auto born = std::move(m_pendingCreate);
    m_pendingCreate.clear();
    for (auto& entity : born)
        add(std::move(entity));
}

std::map<std::string, int> EntityManager::componentCounts() const {
    std::map<std::string, int> counts;
    for (const Entity* e : m_order)
        for (const auto& c : e->components())
            ++counts[c->type().name];
    return counts;
}

} // namespace kage::scene
