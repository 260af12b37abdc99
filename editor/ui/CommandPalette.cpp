#include "editor/ui/CommandPalette.h"

#include <QKeyEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <numeric>

namespace kage::studio::ui {

namespace {
constexpr int kMaxShown = 200;
}

CommandPalette::CommandPalette(QWidget* parent) : QDialog(parent) {
    setObjectName("commandPalette");
    setWindowTitle(tr("Command Palette"));
    setWindowFlags(windowFlags() | Qt::FramelessWindowHint);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_field = new QLineEdit(this);
    m_field->setPlaceholderText(tr("Type an action, template, entity or console line…"));
    m_field->installEventFilter(this);
    layout->addWidget(m_field);
    m_list = new QListWidget(this);
    layout->addWidget(m_list);
    resize(560, 380);
    connect(m_field, &QLineEdit::textChanged, this, &CommandPalette::update);
    connect(m_field, &QLineEdit::returnPressed, this, &CommandPalette::runCurrent);
    connect(m_list, &QListWidget::itemActivated, this, &CommandPalette::runCurrent);
}

int CommandPalette::score(const QString& pattern, const QString& text) {
    if (pattern.isEmpty()) return 0;
    int score = 0, at = 0, run = 0;
    for (QChar wanted : pattern) {
        if (wanted.isSpace()) continue;
        int found = -1;
        for (int i = at; i < text.size(); ++i)
            if (text[i].toLower() == wanted.toLower()) {
                found = i;
                break;
            }
        if (found < 0) return -1;
        bool wordStart = found == 0 || !text[found - 1].isLetterOrNumber() ||
                         (text[found].isUpper() && text[found - 1].isLower());
        run = found == at && at > 0 ? run + 1 : 0;
        score += 1 + (wordStart ? 8 : 0) + run * 4 - std::min(found - at, 10);
        at = found + 1;
    }
    return score * 4 - std::min<int>(int(text.size()), 80) / 4;
}

void CommandPalette::setEntries(std::vector<Entry> entries) {
    m_entries = std::move(entries);
    update();
}

QStringList CommandPalette::matches() const {
    QStringList result;
    for (int i = 0; i < m_list->count(); ++i)
        result << m_list->item(i)->data(Qt::UserRole + 1).toString();
    return result;
}

void CommandPalette::update() {
    QString pattern = m_field->text().trimmed();
    std::vector<std::pair<int, int>> scored; // score, index
    for (int i = 0; i < int(m_entries.size()); ++i) {
        int s = score(pattern, m_entries[std::size_t(i)].text);
        if (s >= 0) scored.push_back({s, i});
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](auto a, auto b) { return a.first > b.first; });
    m_list->clear();
    m_shown.clear();
    for (const auto& [s, i] : scored) {
        if (int(m_shown.size()) >= kMaxShown) break;
        const Entry& entry = m_entries[std::size_t(i)];
        auto* item = new QListWidgetItem(
            QStringLiteral("%1  —  %2").arg(entry.text, entry.category), m_list);
        item->setData(Qt::UserRole + 1, entry.text);
        m_shown.push_back(i);
    }
    // A typed console line that is no entry can still be run.
    if (m_fallback && !pattern.isEmpty() && pattern.contains(QLatin1Char('.'))) {
        auto* item = new QListWidgetItem(tr("Run in console: %1").arg(pattern), m_list);
        item->setData(Qt::UserRole + 1, pattern);
        m_shown.push_back(-1);
    }
    if (m_list->count() > 0) m_list->setCurrentRow(0);
}

void CommandPalette::runCurrent() {
    int row = m_list->currentRow();
    if (row < 0 || row >= int(m_shown.size())) return;
    int index = m_shown[std::size_t(row)];
    QString typed = m_field->text().trimmed();
    accept(); // close first: what runs may open a dialog of its own
    if (index < 0) {
        if (m_fallback) m_fallback(typed);
        return;
    }
    if (m_entries[std::size_t(index)].run) m_entries[std::size_t(index)].run();
}

bool CommandPalette::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_field && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Down || key->key() == Qt::Key_Up) {
            int row = m_list->currentRow() + (key->key() == Qt::Key_Down ? 1 : -1);
            if (row >= 0 && row < m_list->count()) m_list->setCurrentRow(row);
            return true;
        }
    }
    return QDialog::eventFilter(watched, event);
}

} // namespace kage::studio::ui
