#include "editor/model/EditCommands.h"

namespace kage::studio::model {

ReplaceEntityCommand::ReplaceEntityCommand(Document& document, EntityLocation where, scene::SceneEntity before,
                                           scene::SceneEntity after, QString text, QString mergeKey)
    : UndoCommand(std::move(text)), m_document(document), m_where(where), m_before(std::move(before)),
      m_after(std::move(after)), m_mergeKey(std::move(mergeKey)) {}

void ReplaceEntityCommand::redo() { m_document.replaceEntity(m_where, m_after); }
void ReplaceEntityCommand::undo() { m_document.replaceEntity(m_where, m_before); }

bool ReplaceEntityCommand::mergeWith(const UndoCommand& other) {
    auto* next = dynamic_cast<const ReplaceEntityCommand*>(&other);
    if (!next || next->m_mergeKey != m_mergeKey || next->m_where.primary != m_where.primary ||
        next->m_where.index != m_where.index)
        return false;
    m_after = next->m_after;
    return true;
}

InsertEntityCommand::InsertEntityCommand(Document& document, EntityLocation where, scene::SceneEntity entity,
                                         bool remove, QString text)
    : UndoCommand(std::move(text)), m_document(document), m_where(where), m_entity(std::move(entity)),
      m_remove(remove) {}

void InsertEntityCommand::redo() {
    if (m_remove) m_document.eraseEntity(m_where);
    else m_document.insertEntity(m_where, m_entity);
}

void InsertEntityCommand::undo() {
    if (m_remove) m_document.insertEntity(m_where, m_entity);
    else m_document.eraseEntity(m_where);
}

} // namespace kage::studio::model
