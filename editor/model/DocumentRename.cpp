#include "editor/model/Document.h"

#include "editor/model/Text.h"

#include <QRegularExpression>

#include <algorithm>
#include <optional>

// Renaming an entity, and finding and rewriting the values that refer to it.

namespace kage::studio::model {

bool Document::renameEntity(const QString& oldName, const QString& newName, QString* error) {
    const scene::SceneEntity* e = entity(oldName);
    if (!e) {
        if (error) *error = QStringLiteral("no entity named `%1`").arg(oldName);
        return false;
    }
    if (oldName == newName) return true;
    QString problem = checkEntityName(newName);
    if (problem.isEmpty() && contains(newName))
        problem =
            QStringLiteral("an entity named `%1` already exists (names are unique in a scene)")
                .arg(newName);
    if (!problem.isEmpty()) {
        if (error) *error = problem;
        return false;
    }
    scene::SceneEntity after = *e;
    after.name = toStd(newName);
    QStringList others = referencesTo(oldName);
    others.removeAll(oldName);
    const bool inherited = templatesMention(oldName);
    auto rewriteOf = [&](const QString& name) {
        scene::SceneEntity changed = name == oldName ? after : *entity(name);
        rewriteReferences(name, changed, oldName, newName, inherited);
        return changed;
    };
    after = rewriteOf(oldName);
    QString title = QStringLiteral("Rename %1 to %2").arg(oldName, newName);
    if (others.isEmpty()) return pushEntityEdit(oldName, after, title);
    m_undo.beginMacro(others.size() == 1
                          ? title + QStringLiteral(" (and 1 reference)")
                          : title + QStringLiteral(" (and %1 references)").arg(others.size()));
    pushEntityEdit(oldName, after, title);
    for (const QString& other : others)
        pushEntityEdit(other, rewriteOf(other),
                       QStringLiteral("Update references in %1").arg(other));
    m_undo.endMacro();
    return true;
}

namespace {

/** `@Old.Component` (not `@OldSuffix.`, not `x@Old.`) anywhere in a value. */
QRegularExpression componentReferenceTo(const QString& name) {
    return QRegularExpression(
        QStringLiteral("(?<![A-Za-z0-9_])@%1(?=\\.)").arg(QRegularExpression::escape(name)));
}

/**
 * `text` with its references to the entity `oldName` renamed to `newName` — `@Old.Component`
 * anywhere, or a whole value `Old` / `@Old` (an Agent's aiManager, a guard's route) — or nullopt
 * when it has none.
 */
std::optional<QString> renamedValue(const QString& text, const QString& oldName,
                                    const QString& newName, const QRegularExpression& reference) {
    const QString t = text.trimmed();
    if (t == oldName) return newName;
    if (t.startsWith(QLatin1Char('@')) && t.mid(1) == oldName) return QLatin1Char('@') + newName;
    if (!text.contains(reference)) return std::nullopt;
    return QString(text).replace(reference, QLatin1Char('@') + newName);
}

bool isTextKind(const std::string& type) {
    return type == "string" || type == "reference";
}

} // namespace

bool Document::templatesMention(const QString& name) const {
    const QRegularExpression reference = componentReferenceTo(name);
    for (const std::string& templateName : m_templates->names())
        if (const scene::EntityTemplate* t = m_templates->find(templateName))
            for (const scene::ValueDecl& v : t->values) {
                if (renamedValue(toQt(v.text), name, name, reference)) return true;
            }
    return false;
}

bool Document::rewriteReferences(const QString& entityName, scene::SceneEntity& entity,
                                 const QString& oldName, const QString& newName,
                                 bool inherited) const {
    const QRegularExpression reference = componentReferenceTo(oldName);
    bool changed = false;
    for (scene::ValueDecl& v : entity.overrides)
        if (auto renamed = renamedValue(toQt(v.text), oldName, newName, reference)) {
            v.text = toStd(*renamed);
            changed = true;
        }
    // A link written in a template (Base/Guard's aiManager `priAI`) cannot change there (other
    // scenes use the template): the entity gets an override with the new name instead.
    if (!inherited) return changed;
    for (const ComponentInfo& c : components(entityName)) {
        if (!c.type) continue;
        for (const scene::PropertyDesc& property : c.type->properties) {
            if (!isTextKind(property.type)) continue;
            const std::string component = toStd(c.name);
            bool overridden = std::any_of(
                entity.overrides.begin(), entity.overrides.end(), [&](const scene::ValueDecl& v) {
                    return v.component == component && v.property == property.name;
                });
            if (overridden) continue;
            auto rewritten = renamedValue(valueText(entityName, c.name, toQt(property.name)),
                                          oldName, newName, reference);
            if (!rewritten) continue;
            entity.setOverride(component, property.name, toStd(*rewritten));
            changed = true;
        }
    }
    return changed;
}

QStringList Document::referencesTo(const QString& entityName) const {
    QStringList result;
    const QString probe = entityName + QStringLiteral("_renamed");
    // Only when a template names the entity can an instance inherit a link to it: a rename
    // in a 10,000-entity scene reads inherited values only then.
    const bool inherited = templatesMention(entityName);
    for (const auto* entities : {&m_scene.primary, &m_scene.entities})
        for (const scene::SceneEntity& e : *entities) {
            scene::SceneEntity copy = e;
            if (rewriteReferences(toQt(e.name), copy, entityName, probe, inherited))
                result << toQt(e.name);
        }
    return result;
}

} // namespace kage::studio::model
