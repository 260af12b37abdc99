#include "editor/model/Document.h"

#include "editor/model/EditCommands.h"

#include "runtime/core/Log.h"
#include "runtime/engine/Engine.h"
#include "runtime/io/Xml.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>

namespace kage::studio::model {

namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }
std::string ss(const QString& text) { return text.toStdString(); }

void logDiagnostics(const core::Diagnostics& diagnostics) {
    for (const core::Diagnostic& d : diagnostics.items())
        core::log(d.severity == core::Severity::Error ? core::LogLevel::Error : core::LogLevel::Warning, "studio",
                  d.toString());
}

} // namespace

Document::Document(QObject* parent)
    : QObject(parent), m_registries(std::make_unique<scene::Registries>()),
      m_templates(std::make_unique<scene::TemplateLibrary>(*m_registries)) {
    connect(&m_undo, &UndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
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
    bool ok = engine::loadProjectContext(ss(project), loaded, *registries, *templates, diagnostics);
    logDiagnostics(diagnostics);
    if (!ok) return fail(QStringLiteral("cannot open project %1:\n%2").arg(project, qs(diagnostics.toString())));

    io::PackageFileSystem files = loaded.fileSystem();
    std::string path = scenePath.isEmpty() ? loaded.startScene : ss(scenePath);
    std::string resolveError;
    auto file = files.tryResolve(path, &resolveError);
    if (!file) return fail(qs(resolveError));
    core::Diagnostics sceneDiagnostics;
    auto scene = scene::loadScene(*file, sceneDiagnostics);
    if (!scene) {
        logDiagnostics(sceneDiagnostics);
        return fail(QStringLiteral("cannot open scene %1:\n%2").arg(qs(path), qs(sceneDiagnostics.toString())));
    }
    scene->path = path;
    // A scene with semantic problems still opens: the studio is where they get fixed.
    scene::checkScene(*scene, *templates, &files, sceneDiagnostics);
    logDiagnostics(sceneDiagnostics);

    m_undo.clear();
    m_selection.clear();
    m_project = std::move(loaded);
    m_files = std::move(files);
    m_scene = std::move(*scene);
    m_templates = std::move(templates); // before the registries it points to are replaced
    m_registries = std::move(registries);
    m_sceneFile = qs(*file);
    m_open = true;
    core::log(core::LogLevel::Info, "studio",
              "opened " + m_project.name + ", scene " + m_scene.path + " (" + std::to_string(m_scene.size()) +
                  " entities)");
    Q_EMIT opened();
    Q_EMIT entitiesChanged();
    Q_EMIT selectionChanged();
    Q_EMIT modifiedChanged(false);
    return true;
}

const scene::SceneEntity* Document::entity(const QString& name) const { return m_scene.find(ss(name)); }

EntityLocation Document::locate(const QString& name) const {
    std::string n = ss(name);
    for (bool primary : {true, false}) {
        const auto& entities = primary ? m_scene.primary : m_scene.entities;
        for (std::size_t i = 0; i < entities.size(); ++i)
            if (entities[i].name == n) return {primary, int(i)};
    }
    return {};
}

std::vector<ComponentInfo> Document::components(const QString& entityName) const {
    std::vector<ComponentInfo> result;
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return result;
    auto add = [&](const std::string& name, const std::string& type, bool fromTemplate) {
        result.push_back({qs(name), qs(type), m_registries->componentTypes.find(type), fromTemplate});
    };
    if (!e->templateName.empty()) {
        core::Diagnostics ignored;
        if (const scene::ResolvedTemplate* resolved = m_templates->resolve(e->templateName, ignored))
            for (const scene::ComponentDecl& c : resolved->components) add(c.name, c.type, true);
    }
    for (const scene::SceneComponent& c : e->components)
        if (!c.type.empty()) add(c.name, c.type, false);
    return result;
}

const ComponentInfo* Document::findComponent(const std::vector<ComponentInfo>& list, const QString& name) const {
    for (const ComponentInfo& c : list)
        if (c.name == name) return &c;
    return nullptr;
}

QString Document::valueText(const QString& entityName, const QString& component, const QString& property) const {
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
        if (const scene::EntityTemplate* t = m_templates->find(name); t && t->complete) names << qs(name);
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
    if (!valid.match(name).hasMatch())
        return QStringLiteral("`%1` is not a valid entity name: use letters, digits, `_` and `-`, starting with a "
                              "letter or `_` (the console writes Entity.Component.property)")
            .arg(name);
    return {};
}

// --- applied by commands ----------------------------------------------------------------

void Document::replaceEntity(EntityLocation where, const scene::SceneEntity& entity) {
    scene::SceneEntity& slot = list(where.primary).at(std::size_t(where.index));
    QString oldName = qs(slot.name);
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
    entities.insert(entities.begin() + std::min<std::ptrdiff_t>(where.index, std::ptrdiff_t(entities.size())), entity);
    Q_EMIT entitiesChanged();
}

void Document::eraseEntity(EntityLocation where) {
    auto& entities = list(where.primary);
    QString name = qs(entities.at(std::size_t(where.index)).name);
    entities.erase(entities.begin() + where.index);
    bool wasSelected = m_selection.removeAll(name) > 0;
    Q_EMIT entitiesChanged();
    if (wasSelected) Q_EMIT selectionChanged();
}

bool Document::pushEntityEdit(const QString& entityName, const scene::SceneEntity& after, const QString& text,
                              const QString& mergeKey) {
    EntityLocation where = locate(entityName);
    if (!where.valid()) return false;
    const scene::SceneEntity& before = list(where.primary)[std::size_t(where.index)];
    m_undo.push(std::make_unique<ReplaceEntityCommand>(*this, where, before, after, text, mergeKey));
    return true;
}

// --- edits ------------------------------------------------------------------------------

bool Document::setProperty(const QString& entityName, const QString& component, const QString& property,
                           const QString& text, QString* error, bool merge) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    auto list = components(entityName);
    const ComponentInfo* info = findComponent(list, component);
    if (!info) return fail(QStringLiteral("entity `%1` has no component `%2`").arg(entityName, component));
    if (!info->type) return fail(QStringLiteral("unknown component type `%1`").arg(info->typeName));
    const scene::PropertyDesc* desc = info->type->property(ss(property));
    if (!desc) return fail(QStringLiteral("component type `%1` has no property `%2`").arg(info->typeName, property));
    std::string parseError;
    auto value = m_registries->propertyTypes.parse(desc->type, ss(text), &parseError, desc);
    if (!value) return fail(QStringLiteral("%1.%2.%3: %4").arg(entityName, component, property, qs(parseError)));
    std::string canonical = m_registries->propertyTypes.format(desc->type, *value);

    scene::SceneEntity after = *e;
    if (!after.setOverride(ss(component), ss(property), canonical)) return true; // already that value
    QString key = merge ? entityName + QLatin1Char('.') + component + QLatin1Char('.') + property : QString();
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Set %1.%2.%3").arg(entityName, component, property), key);
}

bool Document::resetProperty(const QString& entityName, const QString& component, const QString& property) {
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
            return c.name == name && c.type.empty() && c.custom.children.empty();
        });
    return pushEntityEdit(entityName, after,
                          QStringLiteral("Reset %1.%2.%3 to template").arg(entityName, component, property));
}

QString Document::createEntity(const QString& templateName, QString* error, bool primary) {
    const scene::EntityTemplate* t = m_templates->find(ss(templateName));
    if (!t) {
        if (error) *error = QStringLiteral("unknown template `%1`").arg(templateName);
        return {};
    }
    if (!t->complete) {
        if (error) *error = QStringLiteral("template `%1` is only a parent and cannot be placed").arg(templateName);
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
        m_undo.push(std::make_unique<InsertEntityCommand>(*this, where, e, true, QStringLiteral("Delete %1").arg(qs(e.name))));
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
        for (scene::ValueDecl& v : copy.overrides) v.where = {};
        created << qs(copy.name);
        m_undo.push(std::make_unique<InsertEntityCommand>(*this, EntityLocation{where.primary, where.index + 1},
                                                          std::move(copy), false,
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
        problem = QStringLiteral("an entity named `%1` already exists (names are unique in a scene)").arg(newName);
    if (!problem.isEmpty()) {
        if (error) *error = problem;
        return false;
    }
    scene::SceneEntity after = *e;
    after.name = ss(newName);
    return pushEntityEdit(oldName, after, QStringLiteral("Rename %1 to %2").arg(oldName, newName));
}

bool Document::addComponent(const QString& entityName, const QString& component, const QString& typeName,
                            QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    if (!m_registries->componentTypes.find(ss(typeName)))
        return fail(QStringLiteral("unknown component type `%1`").arg(typeName));
    if (checkEntityName(component).size() || findComponent(components(entityName), component))
        return fail(QStringLiteral("entity `%1` already has a component `%2` (or the name is not valid)")
                        .arg(entityName, component));
    scene::SceneEntity after = *e;
    // A section that only held overrides of a component with this name cannot exist (it would
    // not resolve), so the new component is simply appended.
    scene::SceneComponent added;
    added.name = ss(component);
    added.type = ss(typeName);
    added.custom.name = "component";
    after.components.push_back(std::move(added));
    return pushEntityEdit(entityName, after, QStringLiteral("Add component %1 to %2").arg(component, entityName));
}

bool Document::removeComponent(const QString& entityName, const QString& component, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return fail(QStringLiteral("no entity named `%1`").arg(entityName));
    std::string name = ss(component);
    auto it = std::find_if(e->components.begin(), e->components.end(),
                           [&](const scene::SceneComponent& c) { return c.name == name && !c.type.empty(); });
    if (it == e->components.end())
        return fail(QStringLiteral("component `%1` comes from template `%2`; a scene can only remove components it "
                                   "added")
                        .arg(component, qs(e->templateName)));
    scene::SceneEntity after = *e;
    std::erase_if(after.components, [&](const scene::SceneComponent& c) { return c.name == name; });
    std::erase_if(after.overrides, [&](const scene::ValueDecl& v) { return v.component == name; });
    return pushEntityEdit(entityName, after, QStringLiteral("Remove component %1 from %2").arg(component, entityName));
}

void Document::setSelection(const QStringList& names) {
    QStringList valid;
    for (const QString& name : names)
        if (contains(name) && !valid.contains(name)) valid << name;
    if (valid == m_selection) return;
    m_selection = valid;
    Q_EMIT selectionChanged();
}

std::string Document::serialize() const { return io::writeXml(scene::sceneToXml(m_scene)); }

bool Document::save(QString* error) { return saveAs(m_sceneFile, error); }

bool Document::saveAs(const QString& file, QString* error) {
    if (!m_open) {
        if (error) *error = QStringLiteral("no scene is open");
        return false;
    }
    // Temporary file beside the target, fsync, rename over it, fsync of the directory.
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

} // namespace kage::studio::model
