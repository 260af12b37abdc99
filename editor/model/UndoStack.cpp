#include "editor/model/UndoStack.h"

namespace kage::studio::model {

/** Several commands applied and reverted as one step. */
class UndoStack::Macro : public UndoCommand {
public:
    explicit Macro(QString text) : UndoCommand(std::move(text)) {}
    void redo() override {
        for (auto& child : children)
            child->redo();
    }
    void undo() override {
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            (*it)->undo();
    }
    std::vector<std::unique_ptr<UndoCommand>> children;
};

UndoStack::UndoStack(QObject* parent) : QObject(parent) {}
UndoStack::~UndoStack() = default;

void UndoStack::notify(bool wasClean, bool couldUndo, bool couldRedo) {
    Q_EMIT indexChanged(m_index);
    if (wasClean != isClean()) Q_EMIT cleanChanged(isClean());
    if (couldUndo != canUndo()) Q_EMIT canUndoChanged(canUndo());
    if (couldRedo != canRedo()) Q_EMIT canRedoChanged(canRedo());
}

void UndoStack::push(std::unique_ptr<UndoCommand> command) {
    command->redo();
    if (!m_openMacros.empty()) {
        m_openMacros.back()->children.push_back(std::move(command));
        return;
    }
    bool wasClean = isClean(), couldUndo = canUndo(), couldRedo = canRedo();
    m_commands.resize(std::size_t(m_index));
    if (m_cleanIndex > m_index)
        m_cleanIndex = -1; // the saved state was undone and is now unreachable
    // Never merge into the saved state: the step after a save must be undoable on its own.
    bool canMerge = m_index > 0 && m_index != m_cleanIndex && command->id() != -1 &&
                    m_commands.back()->id() == command->id();
    if (canMerge && m_commands.back()->mergeWith(*command)) {
        notify(wasClean, couldUndo, couldRedo);
        return;
    }
    m_commands.push_back(std::move(command));
    ++m_index;
    notify(wasClean, couldUndo, couldRedo);
}

void UndoStack::beginMacro(const QString& text) {
    auto macro = std::make_unique<Macro>(text);
    Macro* raw = macro.get();
    if (!m_openMacros.empty()) {
        m_openMacros.back()->children.push_back(std::move(macro));
    } else {
        bool wasClean = isClean(), couldUndo = canUndo(), couldRedo = canRedo();
        m_commands.resize(std::size_t(m_index));
        if (m_cleanIndex > m_index) m_cleanIndex = -1;
        m_commands.push_back(std::move(macro));
        ++m_index;
        m_openMacros.push_back(raw);
        notify(wasClean, couldUndo, couldRedo);
        return;
    }
    m_openMacros.push_back(raw);
}

void UndoStack::endMacro() {
    if (m_openMacros.empty()) return;
    bool couldUndo = canUndo(), couldRedo = canRedo();
    m_openMacros.pop_back();
    if (m_openMacros.empty()) {
        // An empty macro changed nothing: drop it so it is not an undo step.
        if (static_cast<Macro*>(m_commands.back().get())->children.empty()) {
            bool wasClean = isClean();
            m_commands.pop_back();
            --m_index;
            notify(wasClean, couldUndo, couldRedo);
            return;
        }
        Q_EMIT indexChanged(m_index); // listeners saw the macro open, when nothing could be undone
        if (couldUndo != canUndo()) Q_EMIT canUndoChanged(canUndo());
        if (couldRedo != canRedo()) Q_EMIT canRedoChanged(canRedo());
    }
}

QString UndoStack::undoText() const {
    return canUndo() ? m_commands[std::size_t(m_index - 1)]->text() : QString();
}
QString UndoStack::redoText() const {
    return canRedo() ? m_commands[std::size_t(m_index)]->text() : QString();
}

const UndoCommand* UndoStack::command(int index) const {
    return index >= 0 && index < count() ? m_commands[std::size_t(index)].get() : nullptr;
}

void UndoStack::setClean() {
    if (inMacro()) return;
    bool wasClean = isClean();
    m_cleanIndex = m_index;
    if (!wasClean) Q_EMIT cleanChanged(true);
}

void UndoStack::clear() {
    bool wasClean = isClean(), couldUndo = canUndo(), couldRedo = canRedo();
    m_openMacros.clear();
    m_commands.clear();
    m_index = 0;
    m_cleanIndex = 0;
    notify(wasClean, couldUndo, couldRedo);
}

void UndoStack::undo() {
    if (!canUndo()) return;
    bool wasClean = isClean(), couldUndo = canUndo(), couldRedo = canRedo();
    --m_index;
    m_commands[std::size_t(m_index)]->undo();
    notify(wasClean, couldUndo, couldRedo);
}

void UndoStack::redo() {
    if (!canRedo()) return;
    bool wasClean = isClean(), couldUndo = canUndo(), couldRedo = canRedo();
    m_commands[std::size_t(m_index)]->redo();
    ++m_index;
    notify(wasClean, couldUndo, couldRedo);
}

} // namespace kage::studio::model
