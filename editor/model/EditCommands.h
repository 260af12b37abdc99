#pragma once

#include "editor/model/Document.h"
#include "editor/model/UndoStack.h"

#include <optional>

namespace kage::studio::model {

/**
 * Replaces one scene entity (at a fixed place in its list) by an edited copy: property
 * overrides set or cleared, components added or removed, a rename. Undo puts the exact
 * previous entity back, so undoing every edit reproduces the file byte for byte. Commands with
 * the same non-empty merge key (one property of one entity being dragged) merge into one step.
 */
class ReplaceEntityCommand : public UndoCommand {
public:
    ReplaceEntityCommand(Document& document, EntityLocation where, scene::SceneEntity before,
                         scene::SceneEntity after, QString text, QString mergeKey = {});
    void redo() override;
    void undo() override;
    int id() const override { return m_mergeKey.isEmpty() ? -1 : 1; }
    bool mergeWith(const UndoCommand& other) override;

private:
    Document& m_document;
    EntityLocation m_where;
    scene::SceneEntity m_before;
    scene::SceneEntity m_after;
    QString m_mergeKey;
};

/** Inserts an entity into the scene (or, with `remove`, takes it out); undo does the opposite. */
class InsertEntityCommand : public UndoCommand {
public:
    InsertEntityCommand(Document& document, EntityLocation where, scene::SceneEntity entity,
                        bool remove, QString text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    EntityLocation m_where;
    scene::SceneEntity m_entity;
    bool m_remove;
};

/**
 * Replaces several entities at once (one property set on every selected entity) as one step.
 * Like ReplaceEntityCommand it merges with the next command of the same key and the same places,
 * so dragging a value with several entities selected is one undo step too.
 */
class ReplaceEntitiesCommand : public UndoCommand {
public:
    struct Change {
        EntityLocation where;
        scene::SceneEntity before;
        scene::SceneEntity after;
    };
    ReplaceEntitiesCommand(Document& document, std::vector<Change> changes, QString text,
                           QString mergeKey = {});
    void redo() override;
    void undo() override;
    int id() const override { return m_mergeKey.isEmpty() ? -1 : 2; }
    bool mergeWith(const UndoCommand& other) override;

private:
    Document& m_document;
    std::vector<Change> m_changes;
    QString m_mergeKey;
};

/**
 * Adds, replaces or removes one template of the document's library (nullopt: not there). The
 * document re-resolves and tells every instance the edit reaches (Document::entityChanged).
 */
class ReplaceTemplateCommand : public UndoCommand {
public:
    ReplaceTemplateCommand(Document& document, std::string name,
                           std::optional<scene::EntityTemplate> before,
                           std::optional<scene::EntityTemplate> after, QString text,
                           QString mergeKey = {});
    void redo() override;
    void undo() override;
    int id() const override { return m_mergeKey.isEmpty() ? -1 : 3; }
    bool mergeWith(const UndoCommand& other) override;

private:
    Document& m_document;
    std::string m_name;
    std::optional<scene::EntityTemplate> m_before;
    std::optional<scene::EntityTemplate> m_after;
    QString m_mergeKey;
};

/** Replaces the whole scene (a recovered autosave); undo brings back the scene as it was. */
class ReplaceSceneCommand : public UndoCommand {
public:
    ReplaceSceneCommand(Document& document, scene::SceneDescription before,
                        scene::SceneDescription after, QString text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    scene::SceneDescription m_before;
    scene::SceneDescription m_after;
};

} // namespace kage::studio::model
