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

QString Autosave::templatesFolder() const {
    QString file = recoveryFile();
    return file.isEmpty() ? QString() : file + QStringLiteral(".templates");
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
    // Edited templates first (`Package__Name.ktemplate`), then the scene, which marks a recovery.
    QDir templates(templatesFolder());
    templates.removeRecursively();
    for (const QString& name : m_document.editedTemplates()) {
        std::string text = m_document.serializeTemplate(name);
        if (text.empty()) continue; // created and undone
        const scene::EntityTemplate* t = m_document.templates().find(name.toStdString());
        auto onDisk = t ? io::readTextFile(t->file, 16u * 1024u * 1024u) : std::nullopt;
        if (onDisk && *onDisk == text) continue;
        QDir().mkpath(templates.path());
        QString target =
            templates.filePath(QString(name).replace(QLatin1Char('/'), QStringLiteral("__")) +
                               QStringLiteral(".ktemplate"));
        if (!io::writeFileAtomically(target.toStdString(), text, &message)) break;
    }
    if (!message.empty() ||
        !io::writeFileAtomically(file.toStdString(), m_document.serialize(), &message)) {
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

std::vector<std::pair<QString, std::string>> Autosave::recoveredTemplates() const {
    std::vector<std::pair<QString, std::string>> result;
    if (!hasRecovery()) return result;
    QDir folder(templatesFolder());
    for (const QString& entry :
         folder.entryList({QStringLiteral("*.ktemplate")}, QDir::Files, QDir::Name)) {
        QString name = entry.chopped(int(sizeof(".ktemplate") - 1))
                           .replace(QStringLiteral("__"), QStringLiteral("/"));
        if (auto text = io::readTextFile(folder.filePath(entry).toStdString(), 16u * 1024u * 1024u))
            result.emplace_back(name, std::move(*text));
    }
    return result;
}

void Autosave::discardRecovery() {
    QString file = recoveryFile();
    if (file.isEmpty()) return;
    if (QFileInfo::exists(file)) QFile::remove(file);
    QDir(templatesFolder()).removeRecursively();
}

} // namespace kage::studio::model
