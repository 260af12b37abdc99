#pragma once

#include "editor/model/SceneConsole.h"

#include <QStringList>
#include <QWidget>

class QLineEdit;
class QPlainTextEdit;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

/**
 * The command-language console against the open scene: `Guard1.Health.maxHealth 120` becomes an
 * undoable override, `Guard1.Health.maxHealth` prints the effective value. Up/Down walk the
 * history.
 */
class ConsoleView : public QWidget {
    Q_OBJECT
public:
    explicit ConsoleView(model::Document& document, QWidget* parent = nullptr);

    /** Runs one line as if typed, printing it and its result. */
    void run(const QString& line);
    QLineEdit* input() const { return m_input; }
    QString transcript() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    model::SceneConsole m_console;
    QPlainTextEdit* m_output;
    QLineEdit* m_input;
    QStringList m_history;
    int m_historyIndex = 0;
};

} // namespace kage::studio::ui
