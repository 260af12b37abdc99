#include "editor/model/Document.h"

#include "editor/model/EditCommands.h"

#include "runtime/core/Log.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/ProjectContext.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <filesystem>

namespace kage::studio::model {

namespace {

QString qs(const std::string& text) {
    return QString::fromStdString(text);
}
std::string ss(const QString& text) {
    return text.toStdString();
}

void logDiagnostics(const core::Diagnostics& diagnostics) {
    for (const core::Diagnostic& d : diagnostics.items())
        core::log(d.severity == core::Severity::Error ? core::LogLevel::Error
                                                      : core::LogLevel::Warning,
                  "studio", d.toString());
}

} // namespace

Document::Document(scene::ModuleRegisterFunction registerModules, QObject* parent)
    : QObject(parent), m_registerModules(registerModules),
      m_registries(std::make_unique<scene::Registries>()),
      m_templates(std::make_unique<scene::TemplateLibrary>(*m_registries)) {
    connect(&m_undo, &UndoStack::cleanChanged, this,
            [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
}

Document::~Document() = default;

bool Document::openProject(const QString& project, const QString& scenePath, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        core::log(core::LogLevel::Error, "studio", ss(message));
        return false;
    };
    // Fresh registries and templates: a module's types must not leak from a previous project.
    auto registries = std::make_unique<scene::Registries>();
    auto templates = std::make_unique<scene::TemplateLibrary>(*registries);
    io::Project loaded;
    core::Diagnostics diagnostics;
    bool ok = scene::loadProjectContext(ss(project), m_registerModules, loaded, *registries,
                                        *templates, diagnostics);
    logDiagnostics(diagnostics);
    if (!ok)
        return fail(
            QStringLiteral("cannot open project %1:\n%2").arg(project, qs(diagnostics.toString())));

    io::PackageFileSystem files = loaded.fileSystem();
    std::string path = scenePath.isEmpty() ? loaded.startScene : ss(scenePath);
    std::string resolveError;
    auto file = files.tryResolve(path, &resolveError);
    if (!file) return fail(qs(resolveError));
    core::Diagnostics sceneDiagnostics;
    auto scene = scene::loadScene(*file, sceneDiagnostics);
    if (!scene) {
        logDiagnostics(sceneDiagnostics);
        return fail(QStringLiteral("cannot open scene %1:\n%2")
                        .arg(qs(path), qs(sceneDiagnostics.toString())));
    }
    scene->path = path;
    // A scene with semantic problems still opens: the studio is where they get fixed.
    scene::checkScene(*scene, *templates, &files, sceneDiagnostics);
    logDiagnostics(sceneDiagnostics);

    m_undo.clear();
    m_selection.clear();
    m_editedTemplates.clear();
    m_templatesAsLoaded.clear();
    m_createdTemplateFiles.clear();
    m_project = std::move(loaded);
    m_files = std::move(files);
    m_scene = std::move(*scene);
    m_templates = std::move(templates); // before the registries it points to are replaced
    m_registries = std::move(registries);
    m_sceneFile = qs(*file);
    m_open = true;
    invalidateIndex();
    core::log(core::LogLevel::Info, "studio",
              "opened " + m_project.name + ", scene " + m_scene.path + " (" +
                  std::to_string(m_scene.size()) + " entities)");
    Q_EMIT opened();
    Q_EMIT entitiesChanged();
    Q_EMIT selectionChanged();
    Q_EMIT modifiedChanged(false);
    return true;
}

bool Document::openScene(const QString& scenePath, QString* error) {
    if (!m_open) {
        if (error) *error = QStringLiteral("no project is open");
        return false;
    }
    return openProject(projectFile(), scenePath, error);
}

const EntityLocation* Document::indexed(const std::string& name) const {
    if (!m_indexValid) {
        m_index.clear();
        m_index.reserve(m_scene.size());
        for (bool primary : {true, false}) {
            const auto& entities = primary ? m_scene.primary : m_scene.entities;
            for (std::size_t i = 0; i < entities.size(); ++i)
                m_index.emplace(entities[i].name,
                                EntityLocation{primary, int(i)}); // the first of a duplicate
        }
        m_indexValid = true;
    }
    auto it = m_index.find(name);
    return it == m_index.end() ? nullptr : &it->second;
}

const scene::SceneEntity* Document::entity(const QString& name) const {
    const EntityLocation* where = indexed(ss(name));
    if (!where) return nullptr;
    const auto& entities = where->primary ? m_scene.primary : m_scene.entities;
    return &entities[std::size_t(where->index)];
}

EntityLocation Document::locate(const QString& name) const {
    const EntityLocation* where = indexed(ss(name));
    return where ? *where : EntityLocation{};
}

std::vector<ComponentInfo> Document::components(const QString& entityName) const {
    std::vector<ComponentInfo> result;
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return result;
    auto add = [&](const std::string& name, const std::string& type, bool fromTemplate) {
        result.push_back(
            {qs(name), qs(type), m_registries->componentTypes.find(type), fromTemplate});
    };
    if (!e->templateName.empty()) {
        core::Diagnostics ignored;
        if (const scene::ResolvedTemplate* resolved =
                m_templates->resolve(e->templateName, ignored))
            for (const scene::ComponentDecl& c : resolved->components)
                add(c.name, c.type, true);
    }
    for (const scene::SceneComponent& c : e->components)
        if (!c.type.empty()) add(c.name, c.type, false);
    return result;
}

const ComponentInfo* Document::findComponent(const std::vector<ComponentInfo>& list,
                                             const QString& name) const {
    for (const ComponentInfo& c : list)
        if (c.name == name) return &c;
    return nullptr;
}

QString Document::valueText(const QString& entityName, const QString& component,
                            const QString& property) const {
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return {};
    auto text = scene::effectiveValueText(*e, ss(component), ss(property), *m_templates);
    return text ? qs(*text) : QString();
}

scene::ValueOrigin Document::origin(const QString& entityName, const QString& component,
                                    const QString& property) const {
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return {};
    return scene::valueOrigin(*e, ss(component), ss(property), *m_templates);
}

QStringList Document::placeableTemplates() const {
    QStringList names;
    for (const std::string& name : m_templates->names())
        if (const scene::EntityTemplate* t = m_templates->find(name); t && t->complete)
            names << qs(name);
    names.sort();
    return names;
}

QString Document::uniqueName(const QString& base) const {
    QString stem = base.isEmpty() ? QStringLiteral("Entity") : base;
    if (!contains(stem)) return stem;
    // Guard1 → Guard2, Guard3, ...; House → House2, House3, ...
    static const QRegularExpression trailingNumber(QStringLiteral("^(.*?)(\\d+)$"));
    int next = 2;
    if (auto match = trailingNumber.match(stem); match.hasMatch()) {
        stem = match.captured(1);
        next = match.captured(2).toInt() + 1;
    }
    for (;; ++next) {
        QString candidate = stem + QString::number(next);
        if (!contains(candidate)) return candidate;
    }
}

QString Document::checkEntityName(const QString& name) {
    static const QRegularExpression valid(QStringLiteral("^[A-Za-z_][A-Za-z0-9_-]*$"));
    if (name.isEmpty()) return QStringLiteral("an entity needs a name");
    if (name == QLatin1String("this"))
        return QStringLiteral(
            "`this` is reserved: `@this.Component` names the entity's own component");
    if (!valid.match(name).hasMatch())
        return QStringLiteral("`%1` is not a valid entity name: use letters, digits, `_` and `-`, "
                              "starting with a "
                              "letter or `_` (the console writes Entity.Component.property)")
            .arg(name);
    return {};
}

// --- applied by commands ----------------------------------------------------------------

void Document::replaceEntity(EntityLocation where, const scene::SceneEntity& entity) {
    scene::SceneEntity& slot = list(where.primary).at(std::size_t(where.index));
    QString oldName = qs(slot.name);
    if (slot.name != entity.name) invalidateIndex();
    slot = entity;
    QString newName = qs(entity.name);
    if (oldName != newName) {
        int at = m_selection.indexOf(oldName);
        if (at >= 0) m_selection[at] = newName;
        Q_EMIT entityRenamed(oldName, newName);
        Q_EMIT entitiesChanged();
        if (at >= 0) Q_EMIT selectionChanged();
    }
    Q_EMIT entityChanged(newName);
}

void Document::insertEntity(EntityLocation where, const scene::SceneEntity& entity) {
    auto& entities = list(where.primary);
    invalidateIndex();
    entities.insert(entities.begin() +
                        std::min<std::ptrdiff_t>(where.index, std::ptrdiff_t(entities.size())),
                    entity);
    Q_EMIT entitiesChanged();
}

void Document::eraseEntity(EntityLocation where) {
    auto& entities = list(where.primary);
    QString name = qs(entities.at(std::size_t(where.index)).name);
    entities.erase(entities.begin() + where.index);
    invalidateIndex();
    bool wasSelected = m_selection.removeAll(name) > 0;
    Q_EMIT entitiesChanged();
    if (wasSelected) Q_EMIT selectionChanged();
}

bool Document::pushEntityEdit(const QString& entityName, const scene::SceneEntity& after,
                              const QString& text, const QString& mergeKey) {
    EntityLocation where = locate(entityName);
    if (!where.valid()) return false;
    const scene::SceneEntity& before = list(where.primary)[std::size_t(where.index)];
    m_undo.push(
        std::make_unique<ReplaceEntityCommand>(*this, where, before, after, text, mergeKey));
    return true;
}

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
    const scene::PropertyDesc* desc = info->type->property(ss(property));
    if (!desc)
        return fail(QStringLiteral("component type `%1` has no property `%2`")
                        .arg(info->typeName, property));
    std::string parseError;
    auto value = m_registries->propertyTypes.parse(desc->type, ss(text), &parseError, desc);
    if (!value)
        return fail(
            QStringLiteral("%1.%2.%3: %4").arg(entityName, component, property, qs(parseError)));
    std::string canonical = m_registries->propertyTypes.format(desc->type, *value);

    scene::SceneEntity after = *e;
    if (!after.setOverride(ss(component), ss(property), canonical))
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
        const scene::PropertyDesc* desc = info->type->property(ss(property));
        if (!desc)
            return fail(QStringLiteral("component type `%1` has no property `%2`")
                            .arg(info->typeName, property));
        std::string parseError;
        auto value = m_registries->propertyTypes.parse(desc->type, ss(text), &parseError, desc);
        if (!value)
            return fail(
                QStringLiteral("%1.%2.%3: %4").arg(name, component, property, qs(parseError)));
        const scene::SceneEntity& before = this->list(where.primary)[std::size_t(where.index)];
        scene::SceneEntity after = before;
        if (after.setOverride(ss(component), ss(property),
                              m_registries->propertyTypes.format(desc->type, *value)))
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
            e && e->override(ss(component), ss(property)))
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
    if (!e || !e->override(ss(component), ss(property))) return false;
    scene::SceneEntity after = *e;
    after.clearOverride(ss(component), ss(property));
    // A section that only held this override goes too, so the file keeps only what differs.
    std::string name = ss(component);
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
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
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
    entity.name = ss(uniqueName(qs(t->shortName())));
    entity.templateName = t->name;
    EntityLocation where{primary, int(list(primary).size())};
    QString name = qs(entity.name);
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
            *this, where, e, true, QStringLiteral("Delete %1").arg(qs(e.name))));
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
        copy.name = ss(uniqueName(name));
        copy.where = {};
        copy.leadingComments.clear(); // a comment above the original describes the original
        for (scene::ValueDecl& v : copy.overrides)
            v.where = {};
        created << qs(copy.name);
        m_undo.push(std::make_unique<InsertEntityCommand>(
            *this, EntityLocation{where.primary, where.index + 1}, std::move(copy), false,
            QStringLiteral("Duplicate %1").arg(name)));
    }
    m_undo.endMacro();
    return created;
}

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
    after.name = ss(newName);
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
                if (renamedValue(qs(v.text), name, name, reference)) return true;
            }
    return false;
}

bool Document::rewriteReferences(const QString& entityName, scene::SceneEntity& entity,
                                 const QString& oldName, const QString& newName,
                                 bool inherited) const {
    const QRegularExpression reference = componentReferenceTo(oldName);
    bool changed = false;
    for (scene::ValueDecl& v : entity.overrides)
        if (auto renamed = renamedValue(qs(v.text), oldName, newName, reference)) {
            v.text = ss(*renamed);
            changed = true;
        }
    // A link written in a template (Base/Guard's aiManager `priAI`) cannot change there (other
    // scenes use the template): the entity gets an override with the new name instead.
    if (!inherited) return changed;
    for (const ComponentInfo& c : components(entityName)) {
        if (!c.type) continue;
        for (const scene::PropertyDesc& property : c.type->properties) {
            if (!isTextKind(property.type)) continue;
            const std::string component = ss(c.name);
            bool overridden = std::any_of(
                entity.overrides.begin(), entity.overrides.end(), [&](const scene::ValueDecl& v) {
                    return v.component == component && v.property == property.name;
                });
            if (overridden) continue;
            auto rewritten = renamedValue(valueText(entityName, c.name, qs(property.name)), oldName,
                                          newName, reference);
            if (!rewritten) continue;
            entity.setOverride(component, property.name, ss(*rewritten));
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
            if (rewriteReferences(qs(e.name), copy, entityName, probe, inherited))
                result << qs(e.name);
        }
    return result;
}

bool Document::addComponent(const QString& entityName, const QString& component,
                            const QString& typeName, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    if (!m_registries->componentTypes.find(ss(typeName)))
        return fail(QStringLiteral("unknown component type `%1`").arg(typeName));
    if (checkEntityName(component).size() || findComponent(components(entityName), component))
        return fail(
            QStringLiteral("entity `%1` already has a component `%2` (or the name is not valid)")
                .arg(entityName, component));
    scene::SceneEntity after = *e;
    // A section that only held overrides of a component with this name cannot exist (it would
    // not resolve), so the new component is simply appended.
    scene::SceneComponent added;
    added.name = ss(component);
    added.type = ss(typeName);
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
    std::string name = ss(component);
    auto it = std::find_if(
        e->components.begin(), e->components.end(),
        [&](const scene::SceneComponent& c) { return c.name == name && !c.type.empty(); });
    if (it == e->components.end())
        return fail(
            QStringLiteral(
                "component `%1` comes from template `%2`; a scene can only remove components it "
                "added")
                .arg(component, qs(e->templateName)));
    scene::SceneEntity after = *e;
    std::erase_if(after.components, [&](const scene::SceneComponent& c) { return c.name == name; });
    std::erase_if(after.overrides, [&](const scene::ValueDecl& v) { return v.component == name; });
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Remove component %1 from %2").arg(component, entityName));
}

void Document::setSelection(const QStringList& names) {
    QStringList valid;
    for (const QString& name : names)
        if (contains(name) && !valid.contains(name)) valid << name;
    if (valid == m_selection) return;
    m_selection = valid;
    Q_EMIT selectionChanged();
}

std::string Document::serialize() const {
    return io::writeXml(scene::sceneToXml(m_scene));
}

bool Document::save(QString* error) {
    return saveAs(m_sceneFile, error);
}

bool Document::saveAs(const QString& file, QString* error) {
    if (!m_open) {
        if (error) *error = QStringLiteral("no scene is open");
        return false;
    }
    // Temporary file beside the target, fsync, rename over it, fsync of the directory.
    // Templates first: a scene saved with instances of a template that is not on disk would not
    // load.
    if (!saveTemplates(error)) return false;
    std::string message;
    if (!io::writeFileAtomically(ss(file), serialize(), &message)) {
        if (error) *error = QStringLiteral("cannot save %1: %2").arg(file, qs(message));
        core::log(core::LogLevel::Error, "studio", "cannot save " + ss(file) + ": " + message);
        return false;
    }
    if (file != m_sceneFile) {
        m_sceneFile = QFileInfo(file).absoluteFilePath();
        if (auto path = m_files.packagePathOf(ss(m_sceneFile))) m_scene.path = *path;
    }
    m_undo.setClean();
    core::log(core::LogLevel::Info, "studio", "saved " + ss(file));
    Q_EMIT saved();
    return true;
}

// --- templates --------------------------------------------------------------------------

std::vector<ComponentInfo> Document::templateComponents(const QString& templateName) const {
    std::vector<ComponentInfo> result;
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(ss(templateName), ignored);
    if (!resolved) return result;
    const scene::EntityTemplate* own = m_templates->find(ss(templateName));
    for (const scene::ComponentDecl& c : resolved->components) {
        // "fromTemplate" here: inherited from a parent (false when the template declares it
        // itself).
        bool declaredHere =
            own && std::any_of(own->components.begin(), own->components.end(),
                               [&](const auto& d) { return d.name == c.name && !d.type.empty(); });
        result.push_back(
            {qs(c.name), qs(c.type), m_registries->componentTypes.find(c.type), !declaredHere});
    }
    return result;
}

QString Document::templateValueText(const QString& templateName, const QString& component,
                                    const QString& property) const {
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(ss(templateName), ignored);
    if (!resolved) return {};
    if (const scene::ResolvedTemplate::Value* v = resolved->value(ss(component), ss(property)))
        return qs(v->decl.text);
    const scene::ComponentDecl* c = resolved->component(ss(component));
    const scene::ComponentType* type = c ? m_registries->componentTypes.find(c->type) : nullptr;
    const scene::PropertyDesc* desc = type ? type->property(ss(property)) : nullptr;
    return desc ? qs(m_registries->propertyTypes.format(desc->type, desc->defaultValue))
                : QString();
}

scene::ValueOrigin Document::templateValueOrigin(const QString& templateName,
                                                 const QString& component,
                                                 const QString& property) const {
    scene::ValueOrigin origin;
    core::Diagnostics ignored;
    const scene::ResolvedTemplate* resolved = m_templates->resolve(ss(templateName), ignored);
    if (!resolved) return origin;
    if (const scene::ResolvedTemplate::Value* v = resolved->value(ss(component), ss(property))) {
        origin.kind = scene::ValueOrigin::Kind::Template;
        origin.templateName = v->fromTemplate;
        origin.where = v->decl.where;
    }
    return origin;
}

QStringList Document::templateInstances(const QString& templateName) const {
    QStringList result;
    std::string name = ss(templateName);
    core::Diagnostics ignored;
    for (const auto* entities : {&m_scene.primary, &m_scene.entities})
        for (const scene::SceneEntity& e : *entities) {
            if (e.templateName.empty()) continue;
            if (e.templateName == name) {
                result << qs(e.name);
                continue;
            }
            const scene::ResolvedTemplate* resolved = m_templates->resolve(e.templateName, ignored);
            if (resolved &&
                std::find(resolved->linearization.begin(), resolved->linearization.end(), name) !=
                    resolved->linearization.end())
                result << qs(e.name);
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
    const scene::PropertyDesc* desc = info->type->property(ss(property));
    if (!desc)
        return fail(QStringLiteral("component type `%1` has no property `%2`")
                        .arg(info->typeName, property));
    std::string parseError;
    auto value = m_registries->propertyTypes.parse(desc->type, ss(text), &parseError, desc);
    if (!value)
        return fail(
            QStringLiteral("%1 %2.%3: %4").arg(templateName, component, property, qs(parseError)));
    return m_registries->propertyTypes.format(desc->type, *value);
}

bool Document::setTemplateValue(const QString& templateName, const QString& component,
                                const QString& property, const QString& text, QString* error,
                                bool merge) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return false;
    }
    auto canonical = checkTemplateValue(templateName, component, property, text, error);
    if (!canonical) return false;
    scene::EntityTemplate after = *t;
    auto it =
        std::find_if(after.values.begin(), after.values.end(), [&](const scene::ValueDecl& v) {
            return v.component == ss(component) && v.property == ss(property);
        });
    if (it != after.values.end()) {
        if (it->text == *canonical) return true;
        it->text = *canonical;
    } else {
        after.values.push_back({ss(component), ss(property), *canonical, {}});
    }
    QString key = merge ? templateName + QLatin1Char(':') + component + QLatin1Char('.') + property
                        : QString();
    return editTemplate(templateName, after,
                        QStringLiteral("Set %1 %2.%3").arg(qs(t->shortName()), component, property),
                        key, error);
}

bool Document::resetTemplateValue(const QString& templateName, const QString& component,
                                  const QString& property) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) return false;
    scene::EntityTemplate after = *t;
    std::string c = ss(component);
    auto removed = std::erase_if(after.values, [&](const scene::ValueDecl& v) {
        return v.component == c && v.property == ss(property);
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
        QStringLiteral("Reset %1 %2.%3").arg(qs(t->shortName()), component, property));
}

QString Document::createTemplate(const QString& package, const QString& shortName,
                                 const QStringList& parents, bool complete, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return QString();
    };
    if (QString problem = checkEntityName(shortName); !problem.isEmpty())
        return fail(problem.replace(QStringLiteral("an entity"), QStringLiteral("a template")));
    auto folder = m_files.packageFolder(ss(package));
    if (!folder) return fail(QStringLiteral("no package `%1` in this project").arg(package));
    QString name = package + QLatin1Char('/') + shortName;
    if (m_templates->find(ss(name)))
        return fail(QStringLiteral("a template `%1` already exists").arg(name));
    QString file = QString::fromStdString(*folder) + QStringLiteral("/templates/") + shortName +
                   QStringLiteral(".ktemplate");
    if (QFileInfo::exists(file)) return fail(QStringLiteral("%1 exists already").arg(file));
    scene::EntityTemplate t;
    t.name = ss(name);
    t.complete = complete;
    t.file = ss(file);
    t.where = {t.file, 1, 1};
    for (const QString& parent : parents) {
        if (!m_templates->find(ss(parent)))
            return fail(QStringLiteral("unknown parent template `%1`").arg(parent));
        t.parents.push_back(ss(parent));
        t.parentLocations.push_back({});
    }
    m_templates->put(t);
    core::Diagnostics diagnostics;
    bool resolves = m_templates->resolve(t.name, diagnostics) != nullptr;
    m_templates->remove(t.name);
    if (!resolves) return fail(qs(diagnostics.toString()));
    m_undo.push(std::make_unique<ReplaceTemplateCommand>(
        *this, t.name, std::nullopt, t,
        parents.isEmpty()
            ? QStringLiteral("Create template %1").arg(name)
            : QStringLiteral("Derive %1 from %2").arg(name, parents.join(QStringLiteral(", ")))));
    return name;
}

bool Document::setTemplateParents(const QString& templateName, const QStringList& parents,
                                  QString* error) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return false;
    }
    scene::EntityTemplate after = *t;
    after.parents.clear();
    after.parentLocations.clear();
    for (const QString& parent : parents) {
        if (!m_templates->find(ss(parent))) {
            if (error) *error = QStringLiteral("unknown parent template `%1`").arg(parent);
            return false;
        }
        after.parents.push_back(ss(parent));
        auto old = std::find(t->parents.begin(), t->parents.end(), ss(parent));
        after.parentLocations.push_back(
            old != t->parents.end() &&
                    std::size_t(old - t->parents.begin()) < t->parentLocations.size()
                ? t->parentLocations[std::size_t(old - t->parents.begin())]
                : core::SourceLocation{});
    }
    if (after.parents == t->parents) return true;
    return editTemplate(templateName, after,
                        QStringLiteral("Set parents of %1").arg(qs(t->shortName())), {}, error);
}

bool Document::setTemplateComplete(const QString& templateName, bool complete, QString* error) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) return false;
    if (t->complete == complete) return true;
    scene::EntityTemplate after = *t;
    after.complete = complete;
    return editTemplate(templateName, after,
                        complete ? QStringLiteral("Make %1 placeable").arg(qs(t->shortName()))
                                 : QStringLiteral("Make %1 a parent only").arg(qs(t->shortName())),
                        {}, error);
}

bool Document::setTemplateDescription(const QString& templateName, const QString& description,
                                      QString* error) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) return false;
    if (t->description == ss(description)) return true;
    scene::EntityTemplate after = *t;
    after.description = ss(description);
    return editTemplate(templateName, after, QStringLiteral("Describe %1").arg(qs(t->shortName())),
                        {}, error);
}

bool Document::addTemplateComponent(const QString& templateName, const QString& component,
                                    const QString& typeName, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) return fail(QStringLiteral("unknown template `%1`").arg(templateName));
    if (!m_registries->componentTypes.find(ss(typeName)))
        return fail(QStringLiteral("unknown component type `%1`").arg(typeName));
    if (!checkEntityName(component).isEmpty() ||
        findComponent(templateComponents(templateName), component))
        return fail(
            QStringLiteral("template `%1` already has a component `%2` (or the name is not valid)")
                .arg(templateName, component));
    scene::EntityTemplate after = *t;
    after.components.push_back({ss(component), ss(typeName), {}});
    return editTemplate(templateName, after,
                        QStringLiteral("Add component %1 to %2").arg(component, qs(t->shortName())),
                        {}, error);
}

bool Document::editTemplate(const QString& templateName, const scene::EntityTemplate& after,
                            const QString& text, const QString& mergeKey, QString* error) {
    std::string name = ss(templateName);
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
        if (error) *error = qs(diagnostics.toString()).trimmed();
        return false;
    }
    m_undo.push(std::make_unique<ReplaceTemplateCommand>(*this, name, std::move(before), after,
                                                         text, mergeKey));
    return true;
}

void Document::replaceTemplate(const std::string& name,
                               const std::optional<scene::EntityTemplate>& entityTemplate) {
    QString qname = qs(name);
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
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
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
        if (templateDiffersFromLoaded(name)) names << qs(name);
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
                    QStringLiteral("cannot save template %1: %2").arg(qs(t->file), qs(message));
            core::log(core::LogLevel::Error, "studio", "cannot save " + t->file + ": " + message);
            return false;
        }
        if (!onDisk) m_createdTemplateFiles[name] = t->file;
        m_templatesAsLoaded[name] = text; // what is on disk now
        core::log(core::LogLevel::Info, "studio", "saved template " + t->file);
    }
    return true;
}

// --- recovery ---------------------------------------------------------------------------

bool Document::applyRecovery(const std::string& text, QString* error,
                             const std::vector<std::pair<QString, std::string>>& templates) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (!m_open) return fail(QStringLiteral("no scene is open"));
    core::Diagnostics diagnostics;
    auto document = io::parseXml(text, ss(m_sceneFile), diagnostics);
    if (!document || document->root.name != "scene")
        return fail(
            QStringLiteral("the recovery file is not a scene: %1").arg(qs(diagnostics.toString())));
    auto recovered = scene::sceneFromXml(*document, diagnostics);
    if (!recovered)
        return fail(
            QStringLiteral("the recovery file does not read: %1").arg(qs(diagnostics.toString())));
    recovered->path = m_scene.path;
    // The recovered templates, read as the library reads their files.
    std::vector<scene::EntityTemplate> recoveredTemplates;
    for (const auto& [name, templateText] : templates) {
        std::string qualified = ss(name);
        std::string package = qualified.substr(0, qualified.find('/'));
        const scene::EntityTemplate* existing = m_templates->find(qualified);
        std::string file = existing ? existing->file : std::string();
        if (file.empty()) {
            auto folder = m_files.packageFolder(package);
            if (!folder) continue; // a package the project no longer has
            file =
                *folder + "/templates/" + qualified.substr(qualified.find('/') + 1) + ".ktemplate";
        }
        core::Diagnostics templateDiagnostics;
        auto parsed = io::parseXml(templateText, file, templateDiagnostics);
        auto t =
            parsed ? scene::templateFromXml(*parsed, package, templateDiagnostics) : std::nullopt;
        if (!t || t->name != qualified)
            return fail(QStringLiteral("the recovered template %1 does not read: %2")
                            .arg(name, qs(templateDiagnostics.toString())));
        t->file = file;
        if (existing && io::writeXml(scene::templateToXml(*existing)) == templateText) continue;
        recoveredTemplates.push_back(std::move(*t));
    }
    bool sceneChanged = io::writeXml(scene::sceneToXml(*recovered)) != serialize();
    if (!sceneChanged && recoveredTemplates.empty()) return true; // nothing to recover
    m_undo.beginMacro(QStringLiteral("Recover autosaved changes"));
    // Templates first, so the recovered scene's instances resolve against them.
    for (scene::EntityTemplate& t : recoveredTemplates) {
        std::optional<scene::EntityTemplate> before;
        if (const scene::EntityTemplate* existing = m_templates->find(t.name)) before = *existing;
        std::string name = t.name;
        m_undo.push(std::make_unique<ReplaceTemplateCommand>(
            *this, name, std::move(before), std::move(t),
            QStringLiteral("Recover template %1").arg(qs(name))));
    }
    if (sceneChanged)
        m_undo.push(std::make_unique<ReplaceSceneCommand>(*this, m_scene, std::move(*recovered),
                                                          QStringLiteral("Recover the scene")));
    m_undo.endMacro();
    return true;
}

void Document::replaceScene(const scene::SceneDescription& scene) {
    m_scene = scene;
    invalidateIndex();
    QStringList kept;
    for (const QString& name : m_selection)
        if (contains(name)) kept << name;
    bool selectionChanged = kept != m_selection;
    m_selection = kept;
    Q_EMIT entitiesChanged();
    for (const std::string& name : m_scene.entityNames())
        Q_EMIT entityChanged(qs(name));
    if (selectionChanged) Q_EMIT this->selectionChanged();
}

} // namespace kage::studio::model
