#include "editor/model/Document.h"

#include "editor/model/EditCommands.h"
#include "editor/model/Text.h"

#include "runtime/core/Log.h"
#include "runtime/io/File.h"
#include "runtime/io/Xml.h"

#include <QFileInfo>

#include <algorithm>
#include <filesystem>
#include <set>

// Templates: queries with inheritance applied, edits (undo steps like entity edits) and saving the
// edited ones.

namespace kage::studio::model {

std::vector<ComponentInfo> Document::templateComponents(const QString& templateName) const {
    std::vector<ComponentInfo> result;
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(toStd(templateName), ignored);
    if (!resolved) return result;
    const scene::EntityTemplate* own = m_templates->find(toStd(templateName));
    for (const scene::ComponentDecl& c : resolved->components) {
        // "fromTemplate" here: inherited from a parent (false when the template declares it
        // itself).
        bool declaredHere =
            own && std::any_of(own->components.begin(), own->components.end(),
                               [&](const auto& d) { return d.name == c.name && !d.type.empty(); });
        result.push_back(
            {toQt(c.name), toQt(c.type), m_registries->componentTypes.find(c.type), !declaredHere});
    }
    return result;
}

QString Document::templateValueText(const QString& templateName, const QString& component,
                                    const QString& property) const {
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(toStd(templateName), ignored);
    if (!resolved) return {};
    if (const scene::ResolvedTemplate::Value* v =
            resolved->value(toStd(component), toStd(property)))
        return toQt(v->decl.text);
    const scene::ComponentDecl* c = resolved->component(toStd(component));
    const scene::ComponentType* type = c ? m_registries->componentTypes.find(c->type) : nullptr;
    const scene::PropertyDesc* desc = type ? type->property(toStd(property)) : nullptr;
    return desc ? toQt(m_registries->propertyTypes.format(desc->type, desc->defaultValue))
                : QString();
}

scene::ValueOrigin Document::templateValueOrigin(const QString& templateName,
                                                 const QString& component,
                                                 const QString& property) const {
    scene::ValueOrigin origin;
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(toStd(templateName), ignored);
    if (!resolved) return origin;
    if (const scene::ResolvedTemplate::Value* v =
            resolved->value(toStd(component), toStd(property))) {
        origin.kind = scene::ValueOrigin::Kind::Template;
        origin.templateName = v->fromTemplate;
        origin.where = v->decl.where;
    }
    return origin;
}

QStringList Document::templateInstances(const QString& templateName) const {
    QStringList result;
    std::string name = toStd(templateName);
    core::Diagnostics ignored;
    for (const auto* entities : {&m_scene.primary, &m_scene.entities})
        for (const scene::SceneEntity& e : *entities) {
            if (e.templateName.empty()) continue;
            if (e.templateName == name) {
                result << toQt(e.name);
                continue;
            }
            const scene::ResolvedTemplate* resolved = m_templates->resolve(e.templateName, ignored);
            if (resolved &&
                std::find(resolved->linearization.begin(), resolved->linearization.end(), name) !=
                    resolved->linearization.end())
                result << toQt(e.name);
        }
    return result;
}

std::optional<std::string> Document::checkTemplateValue(const QString& templateName,
                                                        const QString& component,
                                                        const QString& property,
                                                        const QString& text, QString* error) const {
    auto fail = [&](const QString& message) -> std::optional<std::string> {
        if (error) *error = message;
        return std::nullopt;
    };
    auto list = templateComponents(templateName);
    const ComponentInfo* info = findComponent(list, component);
    if (!info)
        return fail(
            QStringLiteral("template `%1` has no component `%2`").arg(templateName, component));
    if (!info->type) return fail(QStringLiteral("unknown component type `%1`").arg(info->typeName));
    return canonicalValue(*info, templateName + QLatin1Char(' '), component, property, text, error);
}

bool Document::setTemplateValue(const QString& templateName, const QString& component,
                                const QString& property, const QString& text, QString* error,
                                bool merge) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return false;
    }
    auto canonical = checkTemplateValue(templateName, component, property, text, error);
    if (!canonical) return false;
    scene::EntityTemplate after = *t;
    auto it =
        std::find_if(after.values.begin(), after.values.end(), [&](const scene::ValueDecl& v) {
            return v.component == toStd(component) && v.property == toStd(property);
        });
    if (it != after.values.end()) {
        if (it->text == *canonical) return true;
        it->text = *canonical;
    } else {
        after.values.push_back({toStd(component), toStd(property), *canonical, {}});
    }
    QString key = merge ? templateName + QLatin1Char(':') + component + QLatin1Char('.') + property
                        : QString();
    return editTemplate(
        templateName, after,
        QStringLiteral("Set %1 %2.%3").arg(toQt(t->shortName()), component, property), key, error);
}

bool Document::resetTemplateValue(const QString& templateName, const QString& component,
                                  const QString& property) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) return false;
    scene::EntityTemplate after = *t;
    std::string c = toStd(component);
    auto removed = std::erase_if(after.values, [&](const scene::ValueDecl& v) {
        return v.component == c && v.property == toStd(property);
    });
    if (removed == 0) return false;
    // A section that only set defaults of an inherited component and is now empty goes too.
    bool stillUsed = std::any_of(after.values.begin(), after.values.end(),
                                 [&](const scene::ValueDecl& v) { return v.component == c; });
    if (!stillUsed)
        std::erase_if(after.components,
                      [&](const scene::ComponentDecl& d) { return d.name == c && d.type.empty(); });
    return editTemplate(
        templateName, after,
        QStringLiteral("Reset %1 %2.%3").arg(toQt(t->shortName()), component, property));
}

QString Document::createTemplate(const QString& package, const QString& shortName,
                                 const QStringList& parents, bool complete, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return QString();
    };
    if (QString problem = checkEntityName(shortName); !problem.isEmpty())
        return fail(problem.replace(QStringLiteral("an entity"), QStringLiteral("a template")));
    auto folder = m_files.packageFolder(toStd(package));
    if (!folder) return fail(QStringLiteral("no package `%1` in this project").arg(package));
    QString name = package + QLatin1Char('/') + shortName;
    if (m_templates->find(toStd(name)))
        return fail(QStringLiteral("a template `%1` already exists").arg(name));
    QString file =
        toQt(*folder) + QStringLiteral("/templates/") + shortName + QStringLiteral(".ktemplate");
    if (QFileInfo::exists(file)) return fail(QStringLiteral("%1 exists already").arg(file));
    scene::EntityTemplate t;
    t.name = toStd(name);
    t.complete = complete;
    t.file = toStd(file);
    t.where = {t.file, 1, 1};
    for (const QString& parent : parents) {
        if (!m_templates->find(toStd(parent)))
            return fail(QStringLiteral("unknown parent template `%1`").arg(parent));
        t.parents.push_back(toStd(parent));
        t.parentLocations.push_back({});
    }
    m_templates->put(t);
    core::Diagnostics diagnostics;
    bool resolves = m_templates->resolve(t.name, diagnostics) != nullptr;
    m_templates->remove(t.name);
    if (!resolves) return fail(toQt(diagnostics.toString()));
    m_undo.push(std::make_unique<ReplaceTemplateCommand>(
        *this, t.name, std::nullopt, t,
        parents.isEmpty()
            ? QStringLiteral("Create template %1").arg(name)
            : QStringLiteral("Derive %1 from %2").arg(name, parents.join(QStringLiteral(", ")))));
    return name;
}

bool Document::setTemplateParents(const QString& templateName, const QStringList& parents,
                                  QString* error) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return false;
    }
    scene::EntityTemplate after = *t;
    after.parents.clear();
    after.parentLocations.clear();
    for (const QString& parent : parents) {
        if (!m_templates->find(toStd(parent))) {
            if (error) *error = QStringLiteral("unknown parent template `%1`").arg(parent);
            return false;
        }
        after.parents.push_back(toStd(parent));
        auto old = std::find(t->parents.begin(), t->parents.end(), toStd(parent));
        after.parentLocations.push_back(
            old != t->parents.end() &&
                    std::size_t(old - t->parents.begin()) < t->parentLocations.size()
                ? t->parentLocations[std::size_t(old - t->parents.begin())]
                : core::SourceLocation{});
    }
    if (after.parents == t->parents) return true;
    return editTemplate(templateName, after,
                        QStringLiteral("Set parents of %1").arg(toQt(t->shortName())), {}, error);
}

bool Document::setTemplateComplete(const QString& templateName, bool complete, QString* error) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) return false;
    if (t->complete == complete) return true;
    scene::EntityTemplate after = *t;
    after.complete = complete;
    return editTemplate(templateName, after,
                        complete
                            ? QStringLiteral("Make %1 placeable").arg(toQt(t->shortName()))
                            : QStringLiteral("Make %1 a parent only").arg(toQt(t->shortName())),
                        {}, error);
}

bool Document::setTemplateDescription(const QString& templateName, const QString& description,
                                      QString* error) {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) return false;
    if (t->description == toStd(description)) return true;
    scene::EntityTemplate after = *t;
    after.description = toStd(description);
    return editTemplate(templateName, after,
                        QStringLiteral("Describe %1").arg(toQt(t->shortName())), {}, error);
}

bool Document::addTemplateComponent(const QString& templateName, const QString& component,
                                    const QString& typeName, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    if (!t) return fail(QStringLiteral("unknown template `%1`").arg(templateName));
    if (!m_registries->componentTypes.find(toStd(typeName)))
        return fail(QStringLiteral("unknown component type `%1`").arg(typeName));
    if (!checkEntityName(component).isEmpty() ||
        findComponent(templateComponents(templateName), component))
        return fail(
            QStringLiteral("template `%1` already has a component `%2` (or the name is not valid)")
                .arg(templateName, component));
    scene::EntityTemplate after = *t;
    after.components.push_back({toStd(component), toStd(typeName), {}});
    return editTemplate(
        templateName, after,
        QStringLiteral("Add component %1 to %2").arg(component, toQt(t->shortName())), {}, error);
}

bool Document::editTemplate(const QString& templateName, const scene::EntityTemplate& after,
                            const QString& text, const QString& mergeKey, QString* error) {
    std::string name = toStd(templateName);
    const scene::EntityTemplate* current = m_templates->find(name);
    if (!current || after.name != name) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return false;
    }
    scene::EntityTemplate before = *current;
    // Try it: the template and everything that inherits from it must still resolve.
    m_templates->put(after);
    core::Diagnostics diagnostics;
    bool resolves = m_templates->resolve(name, diagnostics) != nullptr;
    std::vector<std::string> pending = m_templates->children(name);
    std::set<std::string> seen{name};
    while (resolves && !pending.empty()) {
        std::string next = pending.back();
        pending.pop_back();
        if (!seen.insert(next).second) continue;
        resolves = m_templates->resolve(next, diagnostics) != nullptr;
        for (const std::string& child : m_templates->children(next))
            pending.push_back(child);
    }
    m_templates->put(before);
    if (!resolves) {
        if (error) *error = toQt(diagnostics.toString()).trimmed();
        return false;
    }
    m_undo.push(std::make_unique<ReplaceTemplateCommand>(*this, name, std::move(before), after,
                                                         text, mergeKey));
    return true;
}

void Document::replaceTemplate(const std::string& name,
                               const std::optional<scene::EntityTemplate>& entityTemplate) {
    QString qname = toQt(name);
    QStringList affected = templateInstances(qname);
    const scene::EntityTemplate* old = m_templates->find(name);
    bool structural = !old || !entityTemplate || old->parents != entityTemplate->parents ||
                      old->complete != entityTemplate->complete;
    if (m_editedTemplates.insert(name).second)
        m_templatesAsLoaded[name] =
            old ? std::optional<std::string>(io::writeXml(scene::templateToXml(*old)))
                : std::nullopt;
    if (entityTemplate)
        m_templates->put(*entityTemplate);
    else
        m_templates->remove(name);
    for (const QString& instance : templateInstances(qname))
        if (!affected.contains(instance)) affected << instance;
    Q_EMIT templateChanged(qname);
    if (structural) Q_EMIT templatesChanged();
    // The viewport and inspector re-read the effective values of every instance the edit reaches.
    for (const QString& instance : affected)
        Q_EMIT entityChanged(instance);
}

std::string Document::serializeTemplate(const QString& templateName) const {
    const scene::EntityTemplate* t = m_templates->find(toStd(templateName));
    return t ? io::writeXml(scene::templateToXml(*t)) : std::string();
}

bool Document::templateDiffersFromLoaded(const std::string& name) const {
    auto loaded = m_templatesAsLoaded.find(name);
    if (loaded == m_templatesAsLoaded.end()) return false;
    const scene::EntityTemplate* t = m_templates->find(name);
    if (!t || !loaded->second) return bool(t) != bool(loaded->second);
    return io::writeXml(scene::templateToXml(*t)) != *loaded->second;
}

QStringList Document::editedTemplates() const {
    QStringList names;
    for (const std::string& name : m_editedTemplates)
        if (templateDiffersFromLoaded(name)) names << toQt(name);
    return names;
}

bool Document::saveTemplates(QString* error) {
    for (const std::string& name : m_editedTemplates) {
        const scene::EntityTemplate* t = m_templates->find(name);
        if (!t) {
            // Created, saved, then undone: the file this session wrote goes again.
            if (auto it = m_createdTemplateFiles.find(name); it != m_createdTemplateFiles.end()) {
                std::error_code ignored;
                std::filesystem::remove(it->second, ignored);
                m_createdTemplateFiles.erase(it);
            }
            continue;
        }
        std::string text = io::writeXml(scene::templateToXml(*t));
        // Edited and undone: the file keeps its bytes (and the comments the data model drops).
        if (auto loaded = m_templatesAsLoaded.find(name);
            loaded != m_templatesAsLoaded.end() && loaded->second == text)
            continue;
        auto onDisk = io::readTextFile(t->file, 16u * 1024u * 1024u);
        if (onDisk && *onDisk == text) continue; // unchanged: the file keeps its bytes and its date
        std::error_code ignored;
        std::filesystem::create_directories(std::filesystem::path(t->file).parent_path(), ignored);
        std::string message;
        if (!io::writeFileAtomically(t->file, text, &message)) {
            if (error)
                *error =
                    QStringLiteral("cannot save template %1: %2").arg(toQt(t->file), toQt(message));
            core::log(core::LogLevel::Error, "studio", "cannot save " + t->file + ": " + message);
            return false;
        }
        if (!onDisk) m_createdTemplateFiles[name] = t->file;
        m_templatesAsLoaded[name] = text; // what is on disk now
        core::log(core::LogLevel::Info, "studio", "saved template " + t->file);
    }
    return true;
}

} // namespace kage::studio::model
