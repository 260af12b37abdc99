#include "editor/model/Autosave.h"

#include "editor/model/Document.h"

#include "runtime/core/Log.h"
#include "runtime/io/Xml.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>

namespace kage::studio::model {

namespace {
constexpr int kDefaultIntervalSeconds = 60;
}

Autosave::Autosave(Document& document, QObject* parent) : QObject(parent), m_document(document) {
    int interval = QSettings()
                       .value(QStringLiteral("autosave/intervalSeconds"), kDefaultIntervalSeconds)
                       .toInt() *
                   1000;
    bool ok = false;
    int fromEnvironment = qEnvironmentVariableIntValue("KAGE_AUTOSAVE_INTERVAL_MS", &ok);
    if (ok && fromEnvironment > 0) interval = fromEnvironment;
    setIntervalMs(interval);
    connect(&m_timer, &QTimer::timeout, this, [this] { autosaveNow(); });
    connect(&m_document.undoStack(), &UndoStack::indexChanged, this,
            [this] { m_changedSinceAutosave = true; });
    connect(&m_document, &Document::opened, this, [this] { m_changedSinceAutosave = false; });
    connect(&m_document, &Document::saved, this, [this] {
        m_changedSinceAutosave = false;
        discardRecovery();
    });
    m_timer.start();
}

void Autosave::setIntervalMs(int milliseconds) {
    m_timer.setInterval(std::max(10, milliseconds));
}

QString Autosave::stateDirectory() {
    QString base = qEnvironmentVariable("XDG_STATE_HOME");
    if (base.isEmpty() || !QDir::isAbsolutePath(base))
        base = QDir::homePath() + QStringLiteral("/.local/state");
    return base + QStringLiteral("/kage");
}

QString Autosave::recoveryFileFor(const QString& sceneFile) {
    QString absolute = QFileInfo(sceneFile).absoluteFilePath();
    QString hash = QString::fromLatin1(
        QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(10));
    return stateDirectory() + QLatin1Char('/') + QFileInfo(absolute).completeBaseName() +
           QLatin1Char('-') + hash + QStringLiteral(".kscene.recovery");
}

QString Autosave::recoveryFile() const {
    return m_document.isOpen() ? recoveryFileFor(m_document.sceneFile()) : QString();
}

bool Autosave::autosaveNow(QString* error) {
    if (!m_document.isOpen()) return false;
    QString file = recoveryFile();
    if (!m_document.isModified()) {
        // Undone back to the file on disk: there is nothing to recover any more.
        if (m_changedSinceAutosave) discardRecovery();
        m_changedSinceAutosave = false;
        return false;
    }
    if (!m_changedSinceAutosave && QFileInfo::exists(file)) return false;
    QDir().mkpath(stateDirectory());
    std::string message;
    if (!io::writeFileAtomically(file.toStdString(), m_document.serialize(), &message)) {
        if (error) *error = QString::fromStdString(message);
        core::log(core::LogLevel::Warning, "studio",
                  "autosave to " + file.toStdString() + " failed: " + message);
        return false;
    }
    m_changedSinceAutosave = false;
    Q_EMIT autosaved(file);
    return true;
}

bool Autosave::hasRecovery() const {
    QString file = recoveryFile();
    return !file.isEmpty() && QFileInfo::exists(file);
}

std::optional<std::string> Autosave::recoveryText() const {
    if (!hasRecovery()) return std::nullopt;
    return io::readTextFile(recoveryFile().toStdString(), 64u * 1024u * 1024u);
}

QDateTime Autosave::recoveryTime() const {
    return QFileInfo(recoveryFile()).lastModified();
}

void Autosave::discardRecovery() {
    QString file = recoveryFile();
    if (!file.isEmpty() && QFileInfo::exists(file)) QFile::remove(file);
}

} // namespace kage::studio::model
