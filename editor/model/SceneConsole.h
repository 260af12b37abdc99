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
 * undoable set-override an inspector edit makes. Component commands (`Guard1.Health.TakeDamage
 * 10`) need a live world and are refused with that explanation until play-in-editor exists.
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
    Document& m_document;
};

} // namespace kage::studio::model
