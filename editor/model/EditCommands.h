#pragma once

#include "editor/model/Document.h"
#include "editor/model/UndoStack.h"

namespace kage::studio::model {

/**
 * Replaces one scene entity (at a fixed place in its list) by an edited copy: property
 * overrides set or cleared, components added or removed, a rename. Undo puts the exact
 * previous entity back, so undoing every edit reproduces the file byte for byte. Commands with
 * the same non-empty merge key (one property of one entity being dragged) merge into one step.
 */
class ReplaceEntityCommand : public UndoCommand {
public:
    ReplaceEntityCommand(Document& document, EntityLocation where, scene::SceneEntity before, scene::SceneEntity after,
                         QString text, QString mergeKey = {});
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
    InsertEntityCommand(Document& document, EntityLocation where, scene::SceneEntity entity, bool remove, QString text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    EntityLocation m_where;
    scene::SceneEntity m_entity;
    bool m_remove;
};

} // namespace kage::studio::model
