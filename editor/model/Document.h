#pragma once

#include "editor/model/UndoStack.h"

#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Project.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/Template.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>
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
 * \code
 * Document document;
 * document.openProject("projects/SilenceOfNight", {}, &error);
 * document.setProperty("Guard1", "Transform", "position", "1 0 2");
 * document.undoStack().undo();
 * document.save(&error);
 * \endcode
 */
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    /** PROJECT is a .kproject or its folder; an empty `scenePath` opens the start scene. */
    bool openProject(const QString& project, const QString& scenePath = {}, QString* error = nullptr);
    bool isOpen() const { return m_open; }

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
    const ComponentInfo* findComponent(const std::vector<ComponentInfo>& list, const QString& name) const;
    /** The effective value text of a property (override, else template, else type default). */
    QString valueText(const QString& entityName, const QString& component, const QString& property) const;
    scene::ValueOrigin origin(const QString& entityName, const QString& component, const QString& property) const;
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
    bool resetProperty(const QString& entityName, const QString& component, const QString& property);
    /** Places an entity of a template (named after it, made unique); returns its name or "". */
    QString createEntity(const QString& templateName, QString* error = nullptr, bool primary = false);
    bool removeEntities(const QStringList& names);
    /** Copies entities (overrides and added components) under fresh names, placed after each original. */
    QStringList duplicateEntities(const QStringList& names);
    bool renameEntity(const QString& oldName, const QString& newName, QString* error = nullptr);
    bool addComponent(const QString& entityName, const QString& component, const QString& typeName,
                      QString* error = nullptr);
    /** Removes a component the scene added (template components cannot be removed in a scene). */
    bool removeComponent(const QString& entityName, const QString& component, QString* error = nullptr);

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

    // --- selection ------------------------------------------------------------------------
    const QStringList& selection() const { return m_selection; }
    /** The entity the inspector shows: the first selected one, or "". */
    QString currentEntity() const { return m_selection.isEmpty() ? QString() : m_selection.front(); }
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

private:
    friend class ReplaceEntityCommand;
    friend class InsertEntityCommand;
    std::vector<scene::SceneEntity>& list(bool primary) { return primary ? m_scene.primary : m_scene.entities; }
    /** Applied by commands. */
    void replaceEntity(EntityLocation where, const scene::SceneEntity& entity);
    void insertEntity(EntityLocation where, const scene::SceneEntity& entity);
    void eraseEntity(EntityLocation where);
    bool pushEntityEdit(const QString& entityName, const scene::SceneEntity& after, const QString& text,
                        const QString& mergeKey = {});

    bool m_open = false;
    io::Project m_project;
    io::PackageFileSystem m_files;
    std::unique_ptr<scene::Registries> m_registries;
    std::unique_ptr<scene::TemplateLibrary> m_templates;
    scene::SceneDescription m_scene;
    QString m_sceneFile;
    QStringList m_selection;
    UndoStack m_undo;
};

} // namespace kage::studio::model
