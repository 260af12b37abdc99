#pragma once

#include "editor/model/UndoStack.h"

#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Project.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/Template.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

namespace kage::studio::model {

/** Which list of the scene an entity is in, and where. */
struct EntityLocation {
    bool primary = false;
    int index = -1;
    bool valid() const { return index >= 0; }
};

/** A component an entity has: from its template (resolved inheritance) or added by the scene. */
struct ComponentInfo {
    QString name;
    QString typeName;
    const scene::ComponentType* type = nullptr; // null when the type is unknown to the registries
    bool fromTemplate = false;
};

/**
 * The open project and scene as the studio edits them. It holds the project (io::Project and its
 * package file system), the registries (built-in modules plus the project's modules), the
 * template library, and the scene in its document form (scene::SceneDescription: templates
 * plus overrides, never live entities), the selection and the undo stack.
 *
 * Every edit goes through a function here that validates it with the runtime's descriptions
 * (property types parse the text, names are kept unique) and pushes one undo command; the
 * modified flag follows the stack's clean state. Saving writes the canonical text
 * (scene::sceneToXml + io::writeXml) atomically (temporary file, fsync, rename, directory fsync).
 *
 * The document does not know the engine: its host says which compiled-in modules fill the
 * registries of each project it opens (before the project's own modules), so the model links
 * only the scene layer and the studio's window passes engine::registerBuiltinModules.
 * \code
 * Document document(engine::registerBuiltinModules);
 * document.openProject("projects/SilenceOfNight", {}, &error);
 * document.setProperty("Guard1", "Transform", "position", "1 0 2");
 * document.undoStack().undo();
 * document.save(&error);
 * \endcode
 */
class Document : public QObject {
    Q_OBJECT
public:
    /** `registerModules` registers the compiled-in modules (null: none, only a project's own). */
    explicit Document(scene::ModuleRegisterFunction registerModules, QObject* parent = nullptr);
    ~Document() override;

    /** PROJECT is a .kproject or its folder; an empty `scenePath` opens the start scene. */
    bool openProject(const QString& project, const QString& scenePath = {},
                     QString* error = nullptr);
    bool isOpen() const { return m_open; }
    /** Opens another scene of the open project (its package path); the undo history starts anew. */
    bool openScene(const QString& scenePath, QString* error = nullptr);
    /** The .kproject the document was opened from. */
    QString projectFile() const { return QString::fromStdString(m_project.file); }

    const io::Project& project() const { return m_project; }
    const io::PackageFileSystem& files() const { return m_files; }
    const scene::Registries& registries() const { return *m_registries; }
    const scene::TemplateLibrary& templates() const { return *m_templates; }
    const scene::SceneDescription& scene() const { return m_scene; }
    /** The scene's file on disk, and its package path (`SilenceOfNight/scenes/Village.kscene`). */
    const QString& sceneFile() const { return m_sceneFile; }
    QString scenePackagePath() const { return QString::fromStdString(m_scene.path); }

    UndoStack& undoStack() { return m_undo; }
    bool isModified() const { return !m_undo.isClean(); }

    // --- queries -------------------------------------------------------------------------
    const scene::SceneEntity* entity(const QString& name) const;
    EntityLocation locate(const QString& name) const;
    bool contains(const QString& name) const { return entity(name) != nullptr; }
    /** The components of an entity: its template's (in inheritance order), then its own. */
    std::vector<ComponentInfo> components(const QString& entityName) const;
    const ComponentInfo* findComponent(const std::vector<ComponentInfo>& list,
                                       const QString& name) const;
    /** The effective value text of a property (override, else template, else type default). */
    QString valueText(const QString& entityName, const QString& component,
                      const QString& property) const;
    scene::ValueOrigin origin(const QString& entityName, const QString& component,
                              const QString& property) const;
    /** Templates that can be placed (complete ones), sorted. */
    QStringList placeableTemplates() const;
    /** `base` when free, else base with the next free number (`Guard1` → `Guard3`). */
    QString uniqueName(const QString& base) const;
    /** Why `name` cannot name an entity, or empty when it can (letters, digits, `_`, `-`). */
    static QString checkEntityName(const QString& name);

    // --- edits: each is one undo step; false (with `error`) when refused ---------------------
    /**
     * Sets an override of `component.property` to `text` in the property type's syntax. The
     * stored text is the type's canonical form. With `merge`, consecutive edits of the same
     * property (a spin box being dragged) merge into one undo step.
     */
    bool setProperty(const QString& entityName, const QString& component, const QString& property,
                     const QString& text, QString* error = nullptr, bool merge = false);
    /** Clears an override so the value comes from the template again. */
    bool resetProperty(const QString& entityName, const QString& component,
                       const QString& property);
    /**
     * setProperty on several entities as one undo step (the inspector with several selected).
     * Refused as a whole when one of them lacks the property or the text does not parse.
     */
    bool setPropertyOf(const QStringList& entityNames, const QString& component,
                       const QString& property, const QString& text, QString* error = nullptr,
                       bool merge = false);
    /**
     * As setPropertyOf, each entity its own value (`texts[i]` for `entityNames[i]`): one
     * component of a vector edited while the selection disagrees on the others.
     */
    bool setPropertiesOf(const QStringList& entityNames, const QString& component,
                         const QString& property, const QStringList& texts,
                         QString* error = nullptr, bool merge = false);
    /** resetProperty on several entities as one undo step; false when none had an override. */
    bool resetPropertyOf(const QStringList& entityNames, const QString& component,
                         const QString& property);
    /** Entities whose overrides name `@entityName.` (a reference to it or one of its components).
     */
    QStringList referencesTo(const QString& entityName) const;
    /** Places an entity of a template (named after it, made unique); returns its name or "". */
    QString createEntity(const QString& templateName, QString* error = nullptr,
                         bool primary = false);
    bool removeEntities(const QStringList& names);
    /** Copies entities (overrides and added components) under fresh names, placed after each
     * original. */
    QStringList duplicateEntities(const QStringList& names);
    /** Renames, and rewrites `@Old.X` references in every entity's overrides in the same undo step.
     */
    bool renameEntity(const QString& oldName, const QString& newName, QString* error = nullptr);
    bool addComponent(const QString& entityName, const QString& component, const QString& typeName,
                      QString* error = nullptr);
    /** Removes a component the scene added (template components cannot be removed in a scene). */
    bool removeComponent(const QString& entityName, const QString& component,
                         QString* error = nullptr);

    /**
     * The general edit the others are made of: replaces an entity's document form with `after`
     * (same name) as one undo step titled `text`. Consecutive edits with the same non-empty
     * `mergeKey` merge (a drag is one step). Level tools (waypoints, trigger boxes) build
     * `after` from entity() and call this; the caller keeps `after` valid for the registries.
     */
    bool editEntity(const QString& entityName, const scene::SceneEntity& after, const QString& text,
                    const QString& mergeKey = {}) {
        return pushEntityEdit(entityName, after, text, mergeKey);
    }

    // --- templates: edits are undo steps like entity edits; saving writes changed templates ---
    /** The components of a template with its inheritance applied. */
    std::vector<ComponentInfo> templateComponents(const QString& templateName) const;
    /** The value text a template gives `component.property` (its own, inherited, or the type
     * default). */
    QString templateValueText(const QString& templateName, const QString& component,
                              const QString& property) const;
    /** Template kind with the template that wrote it (the template itself when it is its own), else
     * TypeDefault. */
    scene::ValueOrigin templateValueOrigin(const QString& templateName, const QString& component,
                                           const QString& property) const;
    /** Entities of the scene whose template is `templateName` or inherits from it. */
    QStringList templateInstances(const QString& templateName) const;
    bool setTemplateValue(const QString& templateName, const QString& component,
                          const QString& property, const QString& text, QString* error = nullptr,
                          bool merge = false);
    /** Removes the template's own value, so it is inherited (or the type default) again. */
    bool resetTemplateValue(const QString& templateName, const QString& component,
                            const QString& property);
    /**
     * A new template `package/shortName` with `parents` (ordered, later ones win); its file is
     * `package/templates/shortName.ktemplate`. Returns the qualified name, or "" with `error`.
     */
    QString createTemplate(const QString& package, const QString& shortName,
                           const QStringList& parents, bool complete, QString* error = nullptr);
    bool setTemplateParents(const QString& templateName, const QStringList& parents,
                            QString* error = nullptr);
    bool setTemplateComplete(const QString& templateName, bool complete, QString* error = nullptr);
    bool setTemplateDescription(const QString& templateName, const QString& description,
                                QString* error = nullptr);
    bool addTemplateComponent(const QString& templateName, const QString& component,
                              const QString& typeName, QString* error = nullptr);
    /**
     * The general template edit: replaces the template by `after` as one undo step, refused
     * (with `error`) when the library would no longer resolve it or one of its descendants
     * (a cycle, an unknown parent, a component type clash).
     */
    bool editTemplate(const QString& templateName, const scene::EntityTemplate& after,
                      const QString& text, const QString& mergeKey = {}, QString* error = nullptr);
    /** The canonical text of a template as saving would write it. */
    std::string serializeTemplate(const QString& templateName) const;
    /** Templates edited since they were loaded (written by save() when their text differs from the
     * file). */
    QStringList editedTemplates() const;

    // --- recovery ---------------------------------------------------------------------------
    /**
     * Replaces the scene by the one in `text` (an autosaved recovery file), and each of
     * `templates` (qualified name, canonical text) by the recovered one, as one undo step, so
     * the document is modified and undo goes back to the files on disk.
     */
    bool applyRecovery(const std::string& text, QString* error = nullptr,
                       const std::vector<std::pair<QString, std::string>>& templates = {});

    // --- selection ------------------------------------------------------------------------
    const QStringList& selection() const { return m_selection; }
    /** The entity the inspector shows: the first selected one, or "". */
    QString currentEntity() const {
        return m_selection.isEmpty() ? QString() : m_selection.front();
    }
    void setSelection(const QStringList& names);

    // --- files ----------------------------------------------------------------------------
    /** The canonical text of the scene as it would be saved. */
    std::string serialize() const;
    bool save(QString* error = nullptr);
    bool saveAs(const QString& file, QString* error = nullptr);

Q_SIGNALS:
    void opened();
    /** Entities were added, removed, renamed or reordered. */
    void entitiesChanged();
    /** Properties or components of one entity changed. */
    void entityChanged(const QString& name);
    void entityRenamed(const QString& oldName, const QString& newName);
    void selectionChanged();
    void modifiedChanged(bool modified);
    void saved();
    /** A template was added, removed or edited (its instances get entityChanged as well). */
    void templateChanged(const QString& name);
    /** Templates were added or removed, or their parents changed. */
    void templatesChanged();

private:
    /** Rewrites in `entity` (named `entityName` in the scene) every value that refers to
     *  `oldName`: `@Old.Component` references, whole values `Old` / `@Old`, and such values it
     *  inherits from templates (as overrides; only looked for when `inherited`). Whether
     *  anything changed. */
    bool rewriteReferences(const QString& entityName, scene::SceneEntity& entity,
                           const QString& oldName, const QString& newName, bool inherited) const;
    /** Whether any template's value names the entity (`Name`, `@Name`, `@Name.X`). */
    bool templatesMention(const QString& name) const;

    friend class ReplaceEntityCommand;
    friend class InsertEntityCommand;
    friend class ReplaceEntitiesCommand;
    friend class ReplaceTemplateCommand;
    friend class ReplaceSceneCommand;
    std::vector<scene::SceneEntity>& list(bool primary) {
        return primary ? m_scene.primary : m_scene.entities;
    }
    /** Applied by commands. */
    void replaceEntity(EntityLocation where, const scene::SceneEntity& entity);
    void insertEntity(EntityLocation where, const scene::SceneEntity& entity);
    void eraseEntity(EntityLocation where);
    void replaceTemplate(const std::string& name,
                         const std::optional<scene::EntityTemplate>& entityTemplate);
    void replaceScene(const scene::SceneDescription& scene);
    /**
     * The canonical text of `text` as the value of `property` in a component of `info`'s
     * (known) type, or nullopt with `error` set. `owner` leads the parse message: "Guard1." or
     * "Base/Guard ".
     */
    std::optional<std::string> canonicalValue(const ComponentInfo& info, const QString& owner,
                                              const QString& component, const QString& property,
                                              const QString& text, QString* error) const;
    std::optional<std::string> checkTemplateValue(const QString& templateName,
                                                  const QString& component, const QString& property,
                                                  const QString& text, QString* error) const;
    bool saveTemplates(QString* error);
    /** Name → place, rebuilt on the first lookup after entities were added, removed or renamed. */
    const EntityLocation* indexed(const std::string& name) const;
    void invalidateIndex() { m_indexValid = false; }
    bool pushEntityEdit(const QString& entityName, const scene::SceneEntity& after,
                        const QString& text, const QString& mergeKey = {});

    bool m_open = false;
    scene::ModuleRegisterFunction m_registerModules = nullptr;
    io::Project m_project;
    io::PackageFileSystem m_files;
    std::unique_ptr<scene::Registries> m_registries;
    std::unique_ptr<scene::TemplateLibrary> m_templates;
    scene::SceneDescription m_scene;
    QString m_sceneFile;
    QStringList m_selection;
    std::set<std::string> m_editedTemplates;
    /** Each edited template's canonical text before its first edit (nullopt: it did not exist),
     *  then as last saved: an edit undone back to it is no change to write or autosave. */
    std::map<std::string, std::optional<std::string>> m_templatesAsLoaded;
    bool templateDiffersFromLoaded(const std::string& name) const;
    std::map<std::string, std::string>
        m_createdTemplateFiles; // template → file this session created
    mutable std::unordered_map<std::string, EntityLocation> m_index;
    mutable bool m_indexValid = false;
    UndoStack m_undo;
};

} // namespace kage::studio::model
