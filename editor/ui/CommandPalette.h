#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QLineEdit;
class QListWidget;

namespace kage::studio::ui {

/**
 * Ctrl+P: one search field over everything the studio can do — the window's actions, "Create"
 * for every placeable template, "Select" for every entity, console lines (properties and
 * commands of the selected entity, or any typed `Entity.Component.member …` line). Matching is
 * fuzzy (the typed letters in order, word starts and runs scored higher); Enter runs the best.
 */
class CommandPalette : public QDialog {
    Q_OBJECT
public:
    struct Entry {
        QString text;     // what is shown and matched
        QString category; // "Action", "Create", "Select", "Console"
        std::function<void()> run;
    };
    explicit CommandPalette(QWidget* parent = nullptr);

    void setEntries(std::vector<Entry> entries);
    /** Called for typed text no entry matches well (a console line). */
    void setFallback(std::function<void(const QString&)> fallback) {
        m_fallback = std::move(fallback);
    }
    QLineEdit* field() const { return m_field; }
    QListWidget* list() const { return m_list; }
    /** The shown entries' texts, best first. */
    QStringList matches() const;

    /**
     * Fuzzy score of `pattern` in `text`: -1 when the letters do not all appear in order, else
     * higher for matches at word starts, consecutive letters and shorter texts.
     */
    static int score(const QString& pattern, const QString& text);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void update();
    void runCurrent();

    QLineEdit* m_field = nullptr;
    QListWidget* m_list = nullptr;
    std::vector<Entry> m_entries;
    std::vector<int> m_shown; // indices into m_entries
    std::function<void(const QString&)> m_fallback;
};

} // namespace kage::studio::ui
