#include "editor/model/EditCommands.h"

namespace kage::studio::model {

ReplaceEntityCommand::ReplaceEntityCommand(Document& document, EntityLocation where,
                                           scene::SceneEntity before, scene::SceneEntity after,
                                           QString text, QString mergeKey)
    : UndoCommand(std::move(text)), m_document(document), m_where(where),
      m_before(std::move(before)), m_after(std::move(after)), m_mergeKey(std::move(mergeKey)) {}

void ReplaceEntityCommand::redo() {
    m_document.replaceEntity(m_where, m_after);
}
void ReplaceEntityCommand::undo() {
    m_document.replaceEntity(m_where, m_before);
}

bool ReplaceEntityCommand::mergeWith(const UndoCommand& other) {
    auto* next = dynamic_cast<const ReplaceEntityCommand*>(&other);
    if (!next || next->m_mergeKey != m_mergeKey || next->m_where.primary != m_where.primary ||
        next->m_where.index != m_where.index)
        return false;
    m_after = next->m_after;
    return true;
}

InsertEntityCommand::InsertEntityCommand(Document& document, EntityLocation where,
                                         scene::SceneEntity entity, bool remove, QString text)
    : UndoCommand(std::move(text)), m_document(document), m_where(where),
      m_entity(std::move(entity)), m_remove(remove) {}

void InsertEntityCommand::redo() {
    if (m_remove)
        m_document.eraseEntity(m_where);
    else
        m_document.insertEntity(m_where, m_entity);
}

void InsertEntityCommand::undo() {
    if (m_remove)
        m_document.insertEntity(m_where, m_entity);
    else
        m_document.eraseEntity(m_where);
}

ReplaceEntitiesCommand::ReplaceEntitiesCommand(Document& document, std::vector<Change> changes,
                                               QString text, QString mergeKey)
    : UndoCommand(std::move(text)), m_document(document), m_changes(std::move(changes)),
      m_mergeKey(std::move(mergeKey)) {}

void ReplaceEntitiesCommand::redo() {
    for (const Change& change : m_changes)
        m_document.replaceEntity(change.where, change.after);
}

void ReplaceEntitiesCommand::undo() {
    for (auto it = m_changes.rbegin(); it != m_changes.rend(); ++it)
        m_document.replaceEntity(it->where, it->before);
}

bool ReplaceEntitiesCommand::mergeWith(const UndoCommand& other) {
    auto* next = dynamic_cast<const ReplaceEntitiesCommand*>(&other);
    if (!next || next->m_mergeKey != m_mergeKey || next->m_changes.size() != m_changes.size())
        return false;
    for (std::size_t i = 0; i < m_changes.size(); ++i)
        if (next->m_changes[i].where.primary != m_changes[i].where.primary ||
            next->m_changes[i].where.index != m_changes[i].where.index)
            return false;
    for (std::size_t i = 0; i < m_changes.size(); ++i)
        m_changes[i].after = next->m_changes[i].after;
    return true;
}

ReplaceTemplateCommand::ReplaceTemplateCommand(Document& document, std::string name,
                                               std::optional<scene::EntityTemplate> before,
                                               std::optional<scene::EntityTemplate> after,
                                               QString text, QString mergeKey)
    : UndoCommand(std::move(text)), m_document(document), m_name(std::move(name)),
      m_before(std::move(before)), m_after(std::move(after)), m_mergeKey(std::move(mergeKey)) {}

void ReplaceTemplateCommand::redo() {
    m_document.replaceTemplate(m_name, m_after);
}
void ReplaceTemplateCommand::undo() {
    m_document.replaceTemplate(m_name, m_before);
}

bool ReplaceTemplateCommand::mergeWith(const UndoCommand& other) {
    auto* next = dynamic_cast<const ReplaceTemplateCommand*>(&other);
    if (!next || next->m_mergeKey != m_mergeKey || next->m_name != m_name) return false;
    m_after = next->m_after;
    return true;
}

ReplaceSceneCommand::ReplaceSceneCommand(Document& document, scene::SceneDescription before,
                                         scene::SceneDescription after, QString text)
    : UndoCommand(std::move(text)), m_document(document), m_before(std::move(before)),
      m_after(std::move(after)) {}

void ReplaceSceneCommand::redo() {
    m_document.replaceScene(m_after);
}
void ReplaceSceneCommand::undo() {
    m_document.replaceScene(m_before);
}

} // namespace kage::studio::model
