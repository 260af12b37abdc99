#pragma once

#include "runtime/core/Log.h"

#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QPlainTextEdit;

namespace kage::studio::ui {

/**
 * The runtime's log in a dock: a core::CallbackSink on the process-wide logger feeds it
 * (records may come from any thread; they are queued to the GUI thread), and a level filter
 * chooses what is shown. Removing the widget removes its sink.
 */
class LogView : public QWidget {
    Q_OBJECT
public:
    explicit LogView(QWidget* parent = nullptr);
    ~LogView() override;

    void setMinimumLevel(core::LogLevel level);
    /** The text shown (tests). */
    QString shownText() const;

private:
    void append(const core::LogRecord& record);
    void render();

    QComboBox* m_level;
    QPlainTextEdit* m_text;
    std::vector<core::LogRecord> m_records;
    std::shared_ptr<core::LogSink> m_sink;
};

} // namespace kage::studio::ui
