#include "editor/model/Document.h"

#include "editor/model/EditCommands.h"
#include "editor/model/Text.h"

#include <algorithm>

// Edits of the scene's entities: properties, entities and components. Each is one undo step.

namespace kage::studio::model {

// --- edits ------------------------------------------------------------------------------

bool Document::setProperty(const QString& entityName, const QString& component,
                           const QString& property, const QString& text, QString* error,
                           bool merge) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    auto list = components(entityName);
    const ComponentInfo* info = findComponent(list, component);
    if (!info)
        return fail(QStringLiteral("entity `%1` has no component `%2`").arg(entityName, component));
    if (!info->type) return fail(QStringLiteral("unknown component type `%1`").arg(info->typeName));
    auto value =
        canonicalValue(*info, entityName + QLatin1Char('.'), component, property, text, error);
    if (!value) return false;
    const std::string& canonical = *value;

    scene::SceneEntity after = *e;
    if (!after.setOverride(toStd(component), toStd(property), canonical))
        return true; // already that value
    QString key =
        merge ? entityName + QLatin1Char('.') + component + QLatin1Char('.') + property : QString();
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Set %1.%2.%3").arg(entityName, component, property), key);
}

bool Document::setPropertyOf(const QStringList& entityNames, const QString& component,
                             const QString& property, const QString& text, QString* error,
                             bool merge) {
    if (entityNames.size() == 1)
        return setProperty(entityNames.front(), component, property, text, error, merge);
    QStringList texts;
    for (int i = 0; i < entityNames.size(); ++i)
        texts << text;
    return setPropertiesOf(entityNames, component, property, texts, error, merge);
}

bool Document::setPropertiesOf(const QStringList& entityNames, const QString& component,
                               const QString& property, const QStringList& texts, QString* error,
                               bool merge) {
    if (texts.size() != entityNames.size()) {
        if (error) *error = QStringLiteral("one value per entity expected");
        return false;
    }
    if (entityNames.size() == 1)
        return setProperty(entityNames.front(), component, property, texts.front(), error, merge);
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    std::vector<ReplaceEntitiesCommand::Change> changes;
    for (int i = 0; i < entityNames.size(); ++i) {
        const QString& name = entityNames[i];
        const QString& text = texts[i];
        EntityLocation where = locate(name);
        if (!where.valid()) return fail(QStringLiteral("no entity named `%1`").arg(name));
        auto list = components(name);
        const ComponentInfo* info = findComponent(list, component);
        if (!info || !info->type)
            return fail(QStringLiteral("entity `%1` has no component `%2` of a known type")
                            .arg(name, component));
        auto value =
            canonicalValue(*info, name + QLatin1Char('.'), component, property, text, error);
        if (!value) return false;
        const scene::SceneEntity& before = this->list(where.primary)[std::size_t(where.index)];
        scene::SceneEntity after = before;
        if (after.setOverride(toStd(component), toStd(property), *value))
            changes.push_back({where, before, std::move(after)});
    }
    if (changes.empty()) return true; // every one already has that value
    QString key = merge ? entityNames.join(QLatin1Char(',')) + QLatin1Char(':') + component +
                              QLatin1Char('.') + property
                        : QString();
    m_undo.push(std::make_unique<ReplaceEntitiesCommand>(
        *this, std::move(changes),
        QStringLiteral("Set %1.%2 on %3 entities").arg(component, property).arg(entityNames.size()),
        key));
    return true;
}

bool Document::resetPropertyOf(const QStringList& entityNames, const QString& component,
                               const QString& property) {
    QStringList overridden;
    for (const QString& name : entityNames)
        if (const scene::SceneEntity* e = entity(name);
            e && e->override(toStd(component), toStd(property)))
            overridden << name;
    if (overridden.isEmpty()) return false;
    if (overridden.size() == 1) return resetProperty(overridden.front(), component, property);
    m_undo.beginMacro(QStringLiteral("Reset %1.%2 on %3 entities")
                          .arg(component, property)
                          .arg(overridden.size()));
    for (const QString& name : overridden)
        resetProperty(name, component, property);
    m_undo.endMacro();
    return true;
}

bool Document::resetProperty(const QString& entityName, const QString& component,
                             const QString& property) {
    const scene::SceneEntity* e = entity(entityName);
    if (!e || !e->override(toStd(component), toStd(property))) return false;
    scene::SceneEntity after = *e;
    after.clearOverride(toStd(component), toStd(property));
    // A section that only held this override goes too, so the file keeps only what differs.
    std::string name = toStd(component);
    bool stillUsed = std::any_of(after.overrides.begin(), after.overrides.end(),
                                 [&](const scene::ValueDecl& v) { return v.component == name; });
    if (!stillUsed)
        std::erase_if(after.components, [&](const scene::SceneComponent& c) {
            return c.name == name && c.type.empty() && c.custom.children.empty() &&
                   c.comments.empty();
        });
    return pushEntityEdit(
        entityName, after,
        QStringLiteral("Reset %1.%2.%3 to template").arg(entityName, component, property));
}

QString Document::createEntity(const QString& templateName, QString* error, bool primary) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return {};
    }
    if (!t->complete) {
        if (error)
            *error = QStringLiteral("template `%1` is only a parent and cannot be placed")
                         .arg(templateName);
        return {};
    }
    scene::SceneEntity entity;
    entity.name = toStd(uniqueName(toQt(t->shortName())));
    entity.templateName = t->name;
    EntityLocation where{primary, int(list(primary).size())};
    QString name = toQt(entity.name);
    m_undo.push(std::make_unique<InsertEntityCommand>(*this, where, std::move(entity), false,
                                                      QStringLiteral("Create %1").arg(name)));
    return name;
}

bool Document::removeEntities(const QStringList& names) {
    std::vector<EntityLocation> places;
    for (const QString& name : names)
        if (EntityLocation where = locate(name); where.valid()) places.push_back(where);
    if (places.empty()) return false;
    // From the back, so the indices of the ones still to remove stay valid.
    std::sort(places.begin(), places.end(), [](const EntityLocation& a, const EntityLocation& b) {
        return a.primary != b.primary ? a.primary < b.primary : a.index > b.index;
    });
    m_undo.beginMacro(places.size() == 1 ? QStringLiteral("Delete %1").arg(names.front())
                                         : QStringLiteral("Delete %1 entities").arg(places.size()));
    for (const EntityLocation& where : places) {
        const scene::SceneEntity& e = list(where.primary)[std::size_t(where.index)];
        m_undo.push(std::make_unique<InsertEntityCommand>(
            *this, where, e, true, QStringLiteral("Delete %1").arg(toQt(e.name))));
    }
    m_undo.endMacro();
    return true;
}

QStringList Document::duplicateEntities(const QStringList& names) {
    QStringList created;
    m_undo.beginMacro(QStringLiteral("Duplicate"));
    for (const QString& name : names) {
        EntityLocation where = locate(name);
        if (!where.valid()) continue;
        scene::SceneEntity copy = list(where.primary)[std::size_t(where.index)];
        copy.name = toStd(uniqueName(name));
        copy.where = {};
        copy.leadingComments.clear(); // a comment above the original describes the original
        for (scene::ValueDecl& v : copy.overrides)
            v.where = {};
        created << toQt(copy.name);
        m_undo.push(std::make_unique<InsertEntityCommand>(
            *this, EntityLocation{where.primary, where.index + 1}, std::move(copy), false,
            QStringLiteral("Duplicate %1").arg(name)));
    }
    m_undo.endMacro();
    return created;
}

bool Document::addComponent(const QString& entityName, const QString& component,
                            const QString& typeName, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    if (!m_registries->componentTypes.find(toStd(typeName)))
        return fail(QStringLiteral("unknown component type `%1`").arg(typeName));
    if (checkEntityName(component).size() || findComponent(components(entityName), component))
        return fail(
            QStringLiteral("entity `%1` already has a component `%2` (or the name is not valid)")
                .arg(entityName, component));
    scene::SceneEntity after = *e;
    // A section that only held overrides of a component with this name cannot exist (it would
    // not resolve), so the new component is simply appended.
    scene::SceneComponent added;
    added.name = toStd(component);
    added.type = toStd(typeName);
    added.custom.name = "component";
    after.components.push_back(std::move(added));
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Add component %1 to %2").arg(component, entityName));
}

bool Document::removeComponent(const QString& entityName, const QString& component,
                               QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    std::string name = toStd(component);
    auto it = std::find_if(
        e->components.begin(), e->components.end(),
        [&](const scene::SceneComponent& c) { return c.name == name && !c.type.empty(); });
    if (it == e->components.end())
        return fail(
            QStringLiteral(
                "component `%1` comes from template `%2`; a scene can only remove components it "
                "added")
                .arg(component, toQt(e->templateName)));
    scene::SceneEntity after = *e;
    std::erase_if(after.components, [&](const scene::SceneComponent& c) { return c.name == name; });
    std::erase_if(after.overrides, [&](const scene::ValueDecl& v) { return v.component == name; });
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Remove component %1 from %2").arg(component, entityName));
}

} // namespace kage::studio::model
