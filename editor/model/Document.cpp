#include "editor/model/Document.h"

#include "editor/model/EditCommands.h"
#include "editor/model/Text.h"

#include "runtime/core/Log.h"
#include "runtime/io/File.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/ProjectContext.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>

// Opening, queries, the changes commands apply, selection, saving and recovery. The edits are in
// DocumentSceneEdits.cpp, DocumentRename.cpp and DocumentTemplateEdits.cpp.

namespace kage::studio::model {

namespace {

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
        core::log(core::LogLevel::Error, "studio", toStd(message));
        return false;
    };
    // Fresh registries and templates: a module's types must not leak from a previous project.
    auto registries = std::make_unique<scene::Registries>();
    auto templates = std::make_unique<scene::TemplateLibrary>(*registries);
    io::Project loaded;
    core::Diagnostics diagnostics;
    bool ok = scene::loadProjectContext(toStd(project), m_registerModules, loaded, *registries,
                                        *templates, diagnostics);
    logDiagnostics(diagnostics);
    if (!ok)
        return fail(QStringLiteral("cannot open project %1:\n%2")
                        .arg(project, toQt(diagnostics.toString())));

    io::PackageFileSystem files = loaded.fileSystem();
    std::string path = scenePath.isEmpty() ? loaded.startScene : toStd(scenePath);
    std::string resolveError;
    auto file = files.tryResolve(path, &resolveError);
    if (!file) return fail(toQt(resolveError));
    core::Diagnostics sceneDiagnostics;
    auto scene = scene::loadScene(*file, sceneDiagnostics);
    if (!scene) {
        logDiagnostics(sceneDiagnostics);
        return fail(QStringLiteral("cannot open scene %1:\n%2")
                        .arg(toQt(path), toQt(sceneDiagnostics.toString())));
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
    m_sceneFile = toQt(*file);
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
    const EntityLocation* where = indexed(toStd(name));
    if (!where) return nullptr;
    const auto& entities = where->primary ? m_scene.primary : m_scene.entities;
    return &entities[std::size_t(where->index)];
}

EntityLocation Document::locate(const QString& name) const {
    const EntityLocation* where = indexed(toStd(name));
    return where ? *where : EntityLocation{};
}

std::vector<ComponentInfo> Document::components(const QString& entityName) const {
    std::vector<ComponentInfo> result;
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return result;
    auto add = [&](const std::string& name, const std::string& type, bool fromTemplate) {
        result.push_back(
            {toQt(name), toQt(type), m_registries->componentTypes.find(type), fromTemplate});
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
    auto text = scene::effectiveValueText(*e, toStd(component), toStd(property), *m_templates);
    return text ? toQt(*text) : QString();
}

scene::ValueOrigin Document::origin(const QString& entityName, const QString& component,
                                    const QString& property) const {
    const scene::SceneEntity* e = entity(entityName);
    if (!e) return {};
    return scene::valueOrigin(*e, toStd(component), toStd(property), *m_templates);
}

QStringList Document::placeableTemplates() const {
    QStringList names;
    for (const std::string& name : m_templates->names())
        if (const scene::EntityTemplate* t = m_templates->find(name); t && t->complete)
            names << toQt(name);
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
    QString oldName = toQt(slot.name);
    if (slot.name != entity.name) invalidateIndex();
    slot = entity;
    QString newName = toQt(entity.name);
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
    QString name = toQt(entities.at(std::size_t(where.index)).name);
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

// --- selection --------------------------------------------------------------------------

void Document::setSelection(const QStringList& names) {
    QStringList valid;
    for (const QString& name : names)
        if (contains(name) && !valid.contains(name)) valid << name;
    if (valid == m_selection) return;
    m_selection = valid;
    Q_EMIT selectionChanged();
}

// --- files ------------------------------------------------------------------------------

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
    if (!io::writeFileAtomically(toStd(file), serialize(), &message)) {
        if (error) *error = QStringLiteral("cannot save %1: %2").arg(file, toQt(message));
        core::log(core::LogLevel::Error, "studio", "cannot save " + toStd(file) + ": " + message);
        return false;
    }
    if (file != m_sceneFile) {
        m_sceneFile = QFileInfo(file).absoluteFilePath();
        if (auto path = m_files.packagePathOf(toStd(m_sceneFile))) m_scene.path = *path;
    }
    m_undo.setClean();
    core::log(core::LogLevel::Info, "studio", "saved " + toStd(file));
    Q_EMIT saved();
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
    auto document = io::parseXml(text, toStd(m_sceneFile), diagnostics);
    if (!document || document->root.name != "scene")
        return fail(QStringLiteral("the recovery file is not a scene: %1")
                        .arg(toQt(diagnostics.toString())));
    auto recovered = scene::sceneFromXml(*document, diagnostics);
    if (!recovered)
        return fail(QStringLiteral("the recovery file does not read: %1")
                        .arg(toQt(diagnostics.toString())));
    recovered->path = m_scene.path;
    // The recovered templates, read as the library reads their files.
    std::vector<scene::EntityTemplate> recoveredTemplates;
    for (const auto& [name, templateText] : templates) {
        std::string qualified = toStd(name);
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
                            .arg(name, toQt(templateDiagnostics.toString())));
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
            QStringLiteral("Recover template %1").arg(toQt(name))));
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
        Q_EMIT entityChanged(toQt(name));
    if (selectionChanged) Q_EMIT this->selectionChanged();
}

std::optional<std::string> Document::canonicalValue(const ComponentInfo& info, const QString& owner,
                                                    const QString& component,
                                                    const QString& property, const QString& text,
                                                    QString* error) const {
    const scene::PropertyDesc* desc = info.type->property(toStd(property));
    if (!desc) {
        if (error)
            *error = QStringLiteral("component type `%1` has no property `%2`")
                         .arg(info.typeName, property);
        return std::nullopt;
    }
    std::string parseError;
    auto value = m_registries->propertyTypes.parse(desc->type, toStd(text), &parseError, desc);
    if (!value) {
        if (error)
            *error =
                QStringLiteral("%1%2.%3: %4").arg(owner, component, property, toQt(parseError));
        return std::nullopt;
    }
    return m_registries->propertyTypes.format(desc->type, *value);
}

} // namespace kage::studio::model
