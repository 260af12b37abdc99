#pragma once

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

namespace kage::studio::model {

/**
 * One undoable edit. redo() applies it (it is called once when the command is pushed), undo()
 * reverts it. A command with an id() other than -1 may absorb the next pushed command of the
 * same id (mergeWith), which is how a continuous drag becomes one undo step.
 */
class UndoCommand {
public:
    explicit UndoCommand(QString text = {}) : m_text(std::move(text)) {}
    virtual ~UndoCommand() = default;

    virtual void redo() = 0;
    virtual void undo() = 0;
    virtual int id() const { return -1; }
    /** Absorbs `other` (pushed right after this one, same id) and returns true, or returns false.
     */
    virtual bool mergeWith(const UndoCommand& /*other*/) { return false; }

    const QString& text() const { return m_text; }
    void setText(QString text) { m_text = std::move(text); }

private:
    QString m_text;
};

/**
 * The studio's command processor: the model's own, in QtCore (Qt 5 keeps QUndoStack in
 * QtWidgets, and the model must not depend on widgets; TrenchBroom's processor is the model).
 * Same shape as QUndoStack: push() runs redo(); undo()/redo() walk the index; a clean index
 * marks the saved state; beginMacro()/endMacro() group several commands into one step.
 * \code
 * UndoStack stack;
 * stack.push(std::make_unique<SetOverrideCommand>(...)); // applied
 * stack.undo();                                         // reverted
 * stack.isClean();                                      // true again
 * \endcode
 */
class UndoStack : public QObject {
    Q_OBJECT
public:
    explicit UndoStack(QObject* parent = nullptr);
    ~UndoStack() override;

    /** Applies the command and records it, dropping anything that was undone. */
    void push(std::unique_ptr<UndoCommand> command);
    void beginMacro(const QString& text);
    void endMacro();
    bool inMacro() const { return !m_openMacros.empty(); }

    bool canUndo() const { return m_index > 0 && !inMacro(); }
    bool canRedo() const { return m_index < int(m_commands.size()) && !inMacro(); }
    QString undoText() const;
    QString redoText() const;
    int count() const { return int(m_commands.size()); }
    int index() const { return m_index; }
    const UndoCommand* command(int index) const;

    bool isClean() const { return m_index == m_cleanIndex; }
    /** -1 when the clean state was discarded (undone past and then replaced). */
    int cleanIndex() const { return m_cleanIndex; }
    void setClean();
    void clear();

public Q_SLOTS:
    void undo();
    void redo();

Q_SIGNALS:
    void indexChanged(int index);
    void cleanChanged(bool clean);
    void canUndoChanged(bool canUndo);
    void canRedoChanged(bool canRedo);

private:
    class Macro;
    void notify(bool wasClean, bool couldUndo, bool couldRedo);

    std::vector<std::unique_ptr<UndoCommand>> m_commands;
    std::vector<Macro*> m_openMacros;
    int m_index = 0;
    int m_cleanIndex = 0;
};

} // namespace kage::studio::model
