#include "editor/ui/ConsoleView.h"

#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace kage::studio::ui {

ConsoleView::ConsoleView(model::Document& document, QWidget* parent)
    : QWidget(parent), m_console(document), m_output(new QPlainTextEdit(this)),
      m_input(new QLineEdit(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_output->setReadOnly(true);
    m_output->setMaximumBlockCount(2000);
    layout->addWidget(m_output);
    m_input->setPlaceholderText(
        tr("Entity.Component.property [value]   e.g. Guard1.Health.maxHealth 120"));
    m_input->setObjectName("consoleInput");
    m_input->installEventFilter(this);
    layout->addWidget(m_input);
    connect(m_input, &QLineEdit::returnPressed, this, [this] {
        QString line = m_input->text();
        m_input->clear();
        run(line);
    });
}

void ConsoleView::run(const QString& line) {
    if (line.trimmed().isEmpty()) return;
    if (m_history.isEmpty() || m_history.back() != line) m_history << line;
    m_historyIndex = int(m_history.size());
    m_output->appendPlainText(QStringLiteral("> ") + line);
    model::ConsoleOutput result = m_console.execute(line);
    if (!result.text.isEmpty())
        m_output->appendPlainText(result.ok ? result.text
                                            : QStringLiteral("error: ") + result.text);
}

QString ConsoleView::transcript() const {
    return m_output->toPlainText();
}

bool ConsoleView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_input && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if ((key->key() == Qt::Key_Up || key->key() == Qt::Key_Down) && !m_history.isEmpty()) {
            m_historyIndex = std::clamp(m_historyIndex + (key->key() == Qt::Key_Up ? -1 : 1), 0,
                                        int(m_history.size()));
            m_input->setText(m_historyIndex < m_history.size() ? m_history[m_historyIndex]
                                                               : QString());
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace kage::studio::ui
