#include "editor/ui/LogView.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPointer>
#include <QVBoxLayout>

namespace kage::studio::ui {

namespace {
constexpr std::size_t kMaxRecords = 5000;

QString line(const core::LogRecord& record) {
    return QStringLiteral("%1 [%2] %3")
        .arg(QString::fromUtf8(core::logLevelName(record.level)),
             QString::fromStdString(record.channel), QString::fromStdString(record.message));
}
} // namespace

LogView::LogView(QWidget* parent)
    : QWidget(parent), m_level(new QComboBox(this)), m_text(new QPlainTextEdit(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout();
    bar->addWidget(new QLabel(tr("Show"), this));
    for (core::LogLevel level : {core::LogLevel::Debug, core::LogLevel::Info,
                                 core::LogLevel::Warning, core::LogLevel::Error})
        m_level->addItem(QString::fromUtf8(core::logLevelName(level)), int(level));
    m_level->setCurrentIndex(1);
    m_level->setObjectName("logLevel");
    bar->addWidget(m_level);
    bar->addStretch();
    layout->addLayout(bar);
    m_text->setReadOnly(true);
    m_text->setMaximumBlockCount(int(kMaxRecords));
    m_text->setLineWrapMode(QPlainTextEdit::NoWrap);
    layout->addWidget(m_text);
    connect(m_level, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { render(); });

    QPointer<LogView> self(this);
    m_sink = std::make_shared<core::CallbackSink>([self](const core::LogRecord& record) {
        QMetaObject::invokeMethod(
            self,
            [self, record] {
                if (self) self->append(record);
            },
            Qt::QueuedConnection);
    });
    // The studio shows information too; the dock's filter decides what a designer sees.
    if (core::Logger::instance().level() > core::LogLevel::Info)
        core::Logger::instance().setLevel(core::LogLevel::Info);
    core::Logger::instance().addSink(m_sink);
}

LogView::~LogView() {
    core::Logger::instance().removeSink(m_sink);
}

void LogView::setMinimumLevel(core::LogLevel level) {
    m_level->setCurrentIndex(m_level->findData(int(level)));
}

QString LogView::shownText() const {
    return m_text->toPlainText();
}

void LogView::append(const core::LogRecord& record) {
    m_records.push_back(record);
    if (m_records.size() > kMaxRecords) m_records.erase(m_records.begin());
    if (int(record.level) >= m_level->currentData().toInt()) m_text->appendPlainText(line(record));
}

void LogView::render() {
    m_text->clear();
    int minimum = m_level->currentData().toInt();
    for (const core::LogRecord& record : m_records)
        if (int(record.level) >= minimum) m_text->appendPlainText(line(record));
}

} // namespace kage::studio::ui
