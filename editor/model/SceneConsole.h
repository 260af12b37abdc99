#pragma once

#include <QString>

namespace kage::studio::model {

class Document;

/** What one console line did: the text to print, and whether it was an error. */
struct ConsoleOutput {
    bool ok = true;
    QString text;
};

/**
 * The command language (`Entity.Component.property [value]`) run against the open document
 * rather than live entities: a read prints the effective value, a write becomes the same
 * undoable set-override an inspector edit makes. A component command (`Guard1.Health.TakeDamage
 * 10`) runs on a copy of the entity and what it changes becomes undoable overrides.
 * \code
 * SceneConsole console(document);
 * console.execute("Guard1.Transform.position 1 0 2"); // undoable override
 * console.execute("Guard1.Transform.position");       // "1 0 2"
 * \endcode
 */
class SceneConsole {
public:
    explicit SceneConsole(Document& document) : m_document(document) {}
    ConsoleOutput execute(const QString& line);

private:
    /**
     * A component command (`Guard1.Health.TakeDamage 10`): run by the runtime's console on a
     * copy of the entity in a scratch world; the properties it changed become overrides of the
     * document in one undo step.
     */
    ConsoleOutput runCommand(const QString& entityName, const QString& componentName,
                             const QString& line);
    Document& m_document;
};

} // namespace kage::studio::model
